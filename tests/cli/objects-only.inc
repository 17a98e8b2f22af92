// A template that declares KF_Objects, a longer name, and not KF_Object itself.
#declare KF_Objects = union { sphere { 0, 1 } }
#declare KF_Object_Radius = 1;
light_source { <0, 10, -10> rgb 1 }
