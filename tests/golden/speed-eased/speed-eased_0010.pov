// Frame 10 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 10;
#declare KF_Frame_Count = 17;
#declare KF_Time = 2.5;
#declare KF_Position = <1.3268625109, 1.1906389169, 0.0685531288>;
#declare KF_Orientation = <0.7650301639, 0.0385260862, 0.6428410293, 0>;
#declare KF_Transform = transform { matrix <0.173510822, 0.0495322978, -0.9835855561,  0.0495322978, 0.9970314814, 0.058947236,  0.9835855561, -0.058947236, 0.1705423034,  1.3268625109, 1.1906389169, 0.0685531288> }
#declare KF_Camera_Location = <3.8329298675, 2.861123899, -5.8165457096>;
#declare KF_Camera_Look_At = <1.3268625109, 1.1906389169, 0.0685531288>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 54.0504009468;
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
