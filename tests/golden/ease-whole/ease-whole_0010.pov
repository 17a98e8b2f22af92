// Frame 10 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 10;
#declare KF_Frame_Count = 17;
#declare KF_Time = 2.5;
#declare KF_Position = <0.971889054, 1.1543778108, 0>;
#declare KF_Orientation = <0.7650301639, 0.0385260862, 0.6428410293, 0>;
#declare KF_Transform = transform { matrix <0.173510822, 0.0495322978, -0.9835855561,  0.0495322978, 0.9970314814, 0.058947236,  0.9835855561, -0.058947236, 0.1705423034,  0.971889054, 1.1543778108, 0> }
#declare KF_Camera_Location = <4.8885515847, 3.8362232952, -10.113447966>;
#declare KF_Camera_Look_At = <0.971889054, 1.1543778108, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-2.5, 0, 0>;
#declare KF_Path_Max = <2.5, 1.1543778108, 1.5>;
#declare KF_Path_Center = <0, 0.5771889054, 0.75>;
#declare KF_Path_Radius = 2.6731343087;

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
