// Frame 3 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 3;
#declare KF_Frame_Count = 11;
#declare KF_Time = 0.75;
#declare KF_Position = <-2.1823795183, 0.5182379518, 0>;
#declare KF_Orientation = <0.996919468, 0, -0.0285714601, 0.0730427686>;
#declare KF_Transform = transform { matrix <0.9876968512, 0.145635516, 0.0569668897,  -0.145635516, 0.9893295079, -0.0041738771,  -0.0569668897, -0.0041738771, 0.9983673433,  -2.1823795183, 0.5182379518, 0> }
#declare KF_Camera_Location = <0.9982114317, 2.306538326, -6.1053897656>;
#declare KF_Camera_Look_At = <-2.1823795183, 0.5182379518, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 50.6610153875;
#declare KF_Camera_Min = <-0.2525746055, 1.9316169297, -6.1053897656>;
#declare KF_Camera_Max = <4.7474253945, 2.4316169297, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3.2895157012, 0.0714834595, 0>;
#declare KF_Path_Max = <2.285165405, 0.6289515701, 0>;
#declare KF_Path_Center = <-0.5021751481, 0.3502175148, 0>;
#declare KF_Path_Radius = 2.8012425872;
#declare KF_Path_Step = 1.0791385193;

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
