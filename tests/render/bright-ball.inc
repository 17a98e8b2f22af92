// A test template for motion blur: a ball that exactly fills the object's bounding
// sphere, glowing evenly white (emission alone: no light, no shading, the same
// linear value 1 wherever it covers a pixel) on black, so that a frame's total linear
// light is the ball's area on screen, and a blurred frame's the mean of its sub-frames'.
global_settings { assumed_gamma 1.0 ambient_light 0 }
#declare KF_Object = sphere { 0, KF_Object_Radius pigment { rgb 1 } finish { emission 1 ambient 0 diffuse 0 } }
background { rgb 0 }
