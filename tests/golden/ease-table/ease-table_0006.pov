// Frame 6 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 6;
#declare KF_Frame_Count = 11;
#declare KF_Time = 1.5;
#declare KF_Position = <-1, 0.4, 0>;
#declare KF_Orientation = <0.9961761012, 0, -0.0698303229, 0.0525062042>;
#declare KF_Transform = transform { matrix <0.984733649, 0.1046108516, 0.1391265976,  -0.1046108516, 0.994486197, -0.0073330504,  -0.1391265976, -0.0073330504, 0.990247452,  -1, 0.4, 0> }
#declare KF_Camera_Location = <1.9285000037, 2.2135094687, -6.1053897656>;
#declare KF_Camera_Look_At = <-1, 0.4, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.321266256;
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
