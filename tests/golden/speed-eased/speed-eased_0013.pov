// Frame 13 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 13;
#declare KF_Frame_Count = 17;
#declare KF_Time = 3.25;
#declare KF_Position = <2.2258963404, 0.8277564923, 1.1396502153>;
#declare KF_Orientation = <0.2227670401, 0, 0.9748717074, 0>;
#declare KF_Transform = transform { matrix <-0.9007496916, 0, -0.4343385695,  0, 1, 0,  0.4343385695, 0, -0.9007496916,  2.2258963404, 0.8277564923, 1.1396502153> }
#declare KF_Camera_Location = <4.8393409325, 2.7017743964, -5.1029756254>;
#declare KF_Camera_Look_At = <2.2258963404, 0.8277564923, 1.1396502153>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.2416871886;
#declare KF_Camera_Min = <0.2474253945, 1.8316169297, -5.9932157578>;
#declare KF_Camera_Max = <5.2474253945, 2.861123899, -4.6053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-2.5, 0, -0.1683276489>;
#declare KF_Path_Max = <2.5, 1.1906389169, 1.5>;
#declare KF_Path_Center = <0, 0.5953194585, 0.6658361756>;
#declare KF_Path_Radius = 2.7018946211;
#declare KF_Path_Step = 0.7009533897;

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
