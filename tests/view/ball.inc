// The viewer's matte test (tests/view/matte-agreement): the true sphere of radius
// KF_Object_Radius about the object's origin, which the test's --gltf-mesh
// (tests/checkers/sphere_glb, a UV sphere of the same radius) approximates, glowing
// evenly white (emission alone: no light, no shading) on black, with no scenery. A
// render's luminance is then the ball's coverage, as the viewer's alpha is.
global_settings { assumed_gamma 1.0 ambient_light 0 }
#declare KF_Object = sphere { 0, KF_Object_Radius pigment { rgb 1 } finish { emission 1 ambient 0 diffuse 0 } }
background { rgb 0 }
