// Frame 2 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 2;
#declare KF_Frame_Count = 11;
#declare KF_Time = 0.5;
#declare KF_Position = <-2.8594841302, 0.585948413, 0>;
#declare KF_Orientation = <0.9963913177, 0, -0.0049110847, 0.0847361977>;
#declare KF_Transform = transform { matrix <0.9855913161, 0.1688608234, 0.0097867244,  -0.1688608234, 0.9856395536, -0.0008322933,  -0.0097867244, -0.0008322933, 0.9999517625,  -2.8594841302, 0.585948413, 0> }
#declare KF_Camera_Location = <0.1232709821, 2.3940323709, -6.1053897656>;
#declare KF_Camera_Look_At = <-2.8594841302, 0.585948413, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.18197355;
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
