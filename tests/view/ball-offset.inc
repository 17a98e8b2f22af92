// The viewer's matte test off the object's origin (tests/view/matte-agreement
// --offset): tests/view/ball.inc's glowing white ball on black, but of 0.3
// KF_Object_Radius about (0.5, 0.3, 0.3) KF_Object_Radius in the object's own axes, so
// that where it is in the image depends on the object's orientation, not only on its
// position. It stays inside the sphere of KF_Object_Radius that the camera frames
// (0.656 + 0.3 of it from the origin). The test's --gltf-mesh is the same ball
// (tests/checkers/sphere_glb RADIUS X Y Z, which mirrors z into glTF's axes).
global_settings { assumed_gamma 1.0 ambient_light 0 }
#declare KF_Object = sphere {
  <0.5, 0.3, 0.3> * KF_Object_Radius, 0.3 * KF_Object_Radius
  pigment { rgb 1 } finish { emission 1 ambient 0 diffuse 0 }
}
background { rgb 0 }
