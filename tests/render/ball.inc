// A test template: a black ball that exactly fills the object's bounding sphere, on
// white, with no lights, so that a render shows its silhouette alone.
global_settings { assumed_gamma 1.0 ambient_light 0 }
#declare KF_Object = sphere { 0, KF_Object_Radius pigment { rgb 0 } finish { ambient 0 diffuse 0 } }
background { rgb 1 }
