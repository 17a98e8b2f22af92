// Frame 7 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 7;
#declare KF_Frame_Count = 11;
#declare KF_Time = 1.75;
#declare KF_Position = <1.3521161958, 0.1647883804, 0>;
#declare KF_Orientation = <0.9884103003, 0, -0.1513801107, 0.0113639927>;
#declare KF_Transform = transform { matrix <0.9539098435, 0.0224645748, 0.2992513214,  -0.0224645748, 0.9997417193, -0.0034405649,  -0.2992513214, -0.0034405649, 0.9541681241,  1.3521161958, 0.1647883804, 0> }
#declare KF_Camera_Location = <3.9243207333, 2.0139273958, -6.1053897656>;
#declare KF_Camera_Look_At = <1.3521161958, 0.1647883804, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 52.1929257902;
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
