// Frame 1 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 1;
#declare KF_Frame_Count = 11;
#declare KF_Time = 0.25;
#declare KF_Position = <-2.1971392288, 0.5197139229, 0>;
#declare KF_Orientation = <0.9969153611, 0, -0.0280558573, 0.0732982375>;
#declare KF_Transform = transform { matrix <0.9876804745, 0.1461442777, 0.0559386301,  -0.1461442777, 0.9892547368, -0.0041128898,  -0.0559386301, -0.0041128898, 0.9984257377,  -2.1971392288, 0.5197139229, 0> }
#declare KF_Camera_Location = <0.4803684821, 2.3583226209, -6.1053897656>;
#declare KF_Camera_Look_At = <-2.1971392288, 0.5197139229, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.9435317454;
#declare KF_Camera_Min = <-0.2525746055, 1.9316169297, -6.1053897656>;
#declare KF_Camera_Max = <4.7474253945, 2.4316169297, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0.1, 0>;
#declare KF_Path_Max = <2, 0.6, 0>;
#declare KF_Path_Center = <-0.5, 0.35, 0>;
#declare KF_Path_Radius = 2.5124689053;
#declare KF_Path_Step = 0.8068650892;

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
