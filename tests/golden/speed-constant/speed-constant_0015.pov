// Frame 15 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 15;
#declare KF_Frame_Count = 17;
#declare KF_Time = 3.75;
#declare KF_Position = <2.6483847903, 0, 0.4147167877>;
#declare KF_Orientation = <0.9951847267, 0, 0.0980171403, 0>;
#declare KF_Transform = transform { matrix <0.9807852804, 0, -0.195090322,  0, 1, 0,  0.195090322, 0, 0.9807852804,  2.6483847903, 0, 0.4147167877> }
#declare KF_Camera_Location = <5.4464265613, 3.6309510409, -11.3532597356>;
#declare KF_Camera_Look_At = <2.6483847903, 0, 0.4147167877>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0, 0>;
#declare KF_Path_Max = <3, 0, 1.4998208015>;
#declare KF_Path_Center = <0, 0, 0.7499104008>;
#declare KF_Path_Radius = 3.0923074894;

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
  angle 51.7740087592
  look_at KF_Camera_Look_At
}

object { KF_Object transform { KF_Transform } }
