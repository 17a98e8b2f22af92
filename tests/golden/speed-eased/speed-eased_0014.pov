// Frame 14 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 14;
#declare KF_Frame_Count = 17;
#declare KF_Time = 3.5;
#declare KF_Position = <2.3755046264, 0.7529724185, 1.3463062634>;
#declare KF_Orientation = <0.0975920887, 0, 0.995226499, 0>;
#declare KF_Transform = transform { matrix <-0.9809515684, 0, -0.1942524656,  0, 1, 0,  0.1942524656, 0, -0.9809515684,  2.3755046264, 0.7529724185, 1.3463062634> }
#declare KF_Camera_Location = <5.0168758193, 2.6341415235, -4.8989458669>;
#declare KF_Camera_Look_At = <2.3755046264, 0.7529724185, 1.3463062634>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.1465155895;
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
