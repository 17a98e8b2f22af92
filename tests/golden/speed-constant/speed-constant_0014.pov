// Frame 14 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 14;
#declare KF_Frame_Count = 17;
#declare KF_Time = 3.5;
#declare KF_Position = <2.3199938582, 0, 0.8485270348>;
#declare KF_Orientation = <0.9807852804, 0, 0.195090322, 0>;
#declare KF_Transform = transform { matrix <0.9238795325, 0, -0.3826834324,  0, 1, 0,  0.3826834324, 0, 0.9238795325,  2.3199938582, 0, 0.8485270348> }
#declare KF_Camera_Location = <5.0221266802, 1.8316169297, -5.4256291534>;
#declare KF_Camera_Look_At = <2.3199938582, 0, 0.8485270348>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 50.9169895834;
#declare KF_Camera_Min = <-0.2525746055, 1.8316169297, -6.1053897656>;
#declare KF_Camera_Max = <5.7474253945, 1.8316169297, -5.1382639497>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0, 0>;
#declare KF_Path_Max = <3, 0, 1.4998208015>;
#declare KF_Path_Center = <0, 0, 0.7499104008>;
#declare KF_Path_Radius = 3.0923074894;
#declare KF_Path_Step = 0.5440881681;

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
