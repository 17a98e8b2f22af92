// Frame 7 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 7;
#declare KF_Frame_Count = 11;
#declare KF_Time = 1.75;
#declare KF_Position = <1.6741772832, 0.1325822717, 0>;
#declare KF_Orientation = <0.9866981722, 0, -0.1624624593, 0.0057154402>;
#declare KF_Transform = transform { matrix <0.9471465661, 0.0112788288, 0.3206028234,  -0.0112788288, 0.9999346675, -0.0018570889,  -0.3206028234, -0.0018570889, 0.9472118986,  1.6741772832, 0.1325822717, 0> }
#declare KF_Camera_Location = <3.9122356217, 2.015135907, -6.1053897656>;
#declare KF_Camera_Look_At = <1.6741772832, 0.1325822717, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 52.9330642201;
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
