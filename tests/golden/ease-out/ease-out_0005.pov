// Frame 5 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 5;
#declare KF_Frame_Count = 11;
#declare KF_Time = 1.25;
#declare KF_Position = <0.4232159371, 0.2576784063, 0>;
#declare KF_Orientation = <0.9924747588, 0, -0.1192884764, 0.0276425849>;
#declare KF_Transform = transform { matrix <0.9700122938, 0.0548691356, 0.2367816036,  -0.0548691356, 0.998471775, -0.0065948837,  -0.2367816036, -0.0065948837, 0.9715405188,  0.4232159371, 0.2576784063, 0> }
#declare KF_Camera_Location = <3.0327678681, 2.1030826823, -6.1053897656>;
#declare KF_Camera_Look_At = <0.4232159371, 0.2576784063, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 52.1053084784;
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
