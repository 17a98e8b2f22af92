// Frame 8 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 8;
#declare KF_Frame_Count = 11;
#declare KF_Time = 2;
#declare KF_Position = <1, 0.2, 0>;
#declare KF_Orientation = <0.9901038767, 0, -0.1392362963, 0.0175375926>;
#declare KF_Transform = transform { matrix <0.9606113733, 0.0347280768, 0.2757167935,  -0.0347280768, 0.9993848657, -0.0048837389,  -0.2757167935, -0.0048837389, 0.9612265076,  1, 0.2, 0> }
#declare KF_Camera_Location = <3.7474253945, 2.0316169297, -6.1053897656>;
#declare KF_Camera_Look_At = <1, 0.2, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.7740087592;
#declare KF_Camera_Min = <-0.2525746055, 1.9316169297, -6.1053897656>;
#declare KF_Camera_Max = <4.7474253945, 2.4316169297, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0.1, 0>;
#declare KF_Path_Max = <2, 0.6, 0>;
#declare KF_Path_Center = <-0.5, 0.35, 0>;
#declare KF_Path_Radius = 2.5124689053;
#declare KF_Path_Step = 0.5024937811;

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
