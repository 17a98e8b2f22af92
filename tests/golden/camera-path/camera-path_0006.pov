// Frame 6 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 6;
#declare KF_Frame_Count = 17;
#declare KF_Time = 1.5;
#declare KF_Position = <-0.8, 0.8, 0>;
#declare KF_Orientation = <0.9537169507, 0.3007057995, 0, 0>;
#declare KF_Transform = transform { matrix <1, 0, 0,  0, 0.8191520443, 0.5735764364,  0, -0.5735764364, 0.8191520443,  -0.8, 0.8, 0> }
#declare KF_Camera_Location = <-0.3475, 6.375, -1.525>;
#declare KF_Camera_Look_At = <-0.8, 0.8, 0>;
#declare KF_Camera_Sky = <-0.2042921284, 0.2736774624, 0.93987519>;
#declare KF_Camera_Angle = 60.5450173528;
#declare KF_Camera_Min = <-1, 1.5, -7>;
#declare KF_Camera_Max = <1.5, 8, 7>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-2.5, 0, 0>;
#declare KF_Path_Max = <2.5, 1.2, 1.5>;
#declare KF_Path_Center = <0, 0.6, 0.75>;
#declare KF_Path_Radius = 2.6781523482;
#declare KF_Path_Step = 0.5117372373;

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
