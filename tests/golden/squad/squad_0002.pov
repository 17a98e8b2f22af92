// Frame 2 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 2;
#declare KF_Frame_Count = 17;
#declare KF_Time = 0.5;
#declare KF_Position = <0, 0.25, 0>;
#declare KF_Orientation = <0.6670725785, 0.7275985054, -0.1600455872, 0>;
#declare KF_Transform = transform { matrix <0.94877082, -0.2328978601, 0.2135240451,  -0.2328978601, -0.05879917, 0.9707220222,  -0.2135240451, -0.9707220222, -0.11002835,  0, 0.25, 0> }
#declare KF_Camera_Location = <2.7474253945, 2.0814441988, -6.1053897656>;
#declare KF_Camera_Look_At = <0, 0.25, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.774310581;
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
