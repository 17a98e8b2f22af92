// Frame 3 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 3;
#declare KF_Frame_Count = 11;
#declare KF_Time = 0.75;
#declare KF_Position = <-2.5883083712, 0.5588308371, 0>;
#declare KF_Orientation = <0.9966862216, 0, -0.014388238, 0.0800596922>;
#declare KF_Transform = transform { matrix <0.9867668486, 0.1595887842, 0.0286811172,  -0.1595887842, 0.9871808914, -0.0023038358,  -0.0286811172, -0.0023038358, 0.9995859572,  -2.5883083712, 0.5588308371, 0> }
#declare KF_Camera_Location = <0.4193317797, 2.3644262912, -6.1053897656>;
#declare KF_Camera_Look_At = <-2.5883083712, 0.5588308371, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.1175512255;
#declare KF_Camera_Min = <-0.2525746055, 1.9316169297, -6.1053897656>;
#declare KF_Camera_Max = <4.7474253945, 2.4316169297, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0.1, 0>;
#declare KF_Path_Max = <2, 0.6, 0>;
#declare KF_Path_Center = <-0.5, 0.35, 0>;
#declare KF_Path_Radius = 2.5124689053;
#declare KF_Path_Step = 0.851559461;

#include "default.inc"
#ifndef (KF_Object)
  #error "the template default.inc declares no KF_Object"
#end

camera {
  perspective
  location KF_Camera_Location
  sky KF_Camera_Sky
  up y
  right x * 1.3333333333
  angle KF_Camera_Angle
  look_at KF_Camera_Look_At
}

object { KF_Object transform { KF_Transform } }
