// A ball of the object's radius, for the scene files of the tests.
#declare KF_Object = sphere { 0, KF_Object_Radius pigment { rgb <0.9, 0.3, 0.1> } }
