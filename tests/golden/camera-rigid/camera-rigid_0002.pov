// Frame 2 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 2;
#declare KF_Frame_Count = 17;
#declare KF_Time = 0.5;
#declare KF_Position = <-2.25, 0, 0.75>;
#declare KF_Orientation = <1, 0, 0, 0>;
#declare KF_Transform = transform { matrix <1, 0, 0,  0, 1, 0,  0, 0, 1,  -2.25, 0, 0.75> }
#declare KF_Camera_Location = <0.4974253945, 1.8316169297, -5.3553897656>;
#declare KF_Camera_Look_At = <-2.25, 0, 0.75>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.7740087592;
#declare KF_Camera_Min = <-0.2525746055, 1.8316169297, -6.1053897656>;
#declare KF_Camera_Max = <5.7474253945, 1.8316169297, -4.6053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0, 0>;
#declare KF_Path_Max = <3, 0, 1.5>;
#declare KF_Path_Center = <0, 0, 0.75>;
#declare KF_Path_Radius = 3.0923292192;
#declare KF_Path_Step = 0.5303300859;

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
