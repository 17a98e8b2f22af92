// Frame 11 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 11;
#declare KF_Frame_Count = 17;
#declare KF_Time = 2.75;
#declare KF_Position = <1.4415780273, 1.1070853741, 0.2787438776>;
#declare KF_Orientation = <0.5967527624, 0, 0.802425162, 0>;
#declare KF_Transform = transform { matrix <-0.2877722813, 0, -0.957698864,  0, 1, 0,  0.957698864, 0, -0.2877722813,  1.4415780273, 1.1070853741, 0.2787438776> }
#declare KF_Camera_Location = <4.04269626, 2.8210572874, -5.650171436>;
#declare KF_Camera_Look_At = <1.4415780273, 1.1070853741, 0.2787438776>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 53.4364122899;
#declare KF_Camera_Min = <0.2474253945, 1.8316169297, -5.9309001351>;
#declare KF_Camera_Max = <5.2474253945, 2.8298481211, -4.6053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-2.5, 0, 0>;
#declare KF_Path_Max = <2.5, 1.1543778108, 1.5>;
#declare KF_Path_Center = <0, 0.5771889054, 0.75>;
#declare KF_Path_Radius = 2.6731343087;
#declare KF_Path_Step = 0.6090144414;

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
