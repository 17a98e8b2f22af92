// The moon of examples/scene/three.txt: a pale grey ball filling its bounding sphere.
#declare KF_Object = sphere {
  0, KF_Object_Radius
  texture { pigment { rgb <0.78, 0.78, 0.74> } finish { diffuse 0.8 } }
}
