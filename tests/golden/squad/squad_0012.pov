// Frame 12 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 12;
#declare KF_Frame_Count = 17;
#declare KF_Time = 3;
#declare KF_Position = <0, 0.5, 0>;
#declare KF_Orientation = <0.5, 0.5, 0.5, 0.5>;
#declare KF_Transform = transform { matrix <0, 1, 0,  0, 0, 1,  1, 0, 0,  0, 0.5, 0> }
#declare KF_Camera_Location = <2.7474253945, 2.3274339335, -6.1053897656>;
#declare KF_Camera_Look_At = <0, 0.5, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.7813114159;
#declare KF_Camera_Min = <2.7474253945, 1.8316169297, -6.1053897656>;
#declare KF_Camera_Max = <2.7474253945, 2.6324476497, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <0, 0, 0>;
#declare KF_Path_Max = <0, 1, 0>;
#declare KF_Path_Center = <0, 0.5, 0>;
#declare KF_Path_Radius = 0.5;
#declare KF_Path_Step = 0.125;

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
