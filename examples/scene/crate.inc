// The crate of examples/scene/three.txt: a wooden-brown cube whose corners touch its
// bounding sphere (half its side is KF_Object_Radius / sqrt(3)).
#declare KF_Object = box {
  -KF_Object_Radius / sqrt(3), KF_Object_Radius / sqrt(3)
  texture { pigment { rgb <0.55, 0.36, 0.16> } finish { specular 0.2 } }
}
