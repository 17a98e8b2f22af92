// Frame 14 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 14;
#declare KF_Frame_Count = 17;
#declare KF_Time = 3.5;
#declare KF_Position = <1.85, 0.95, 0.75>;
#declare KF_Orientation = <0.3826834324, 0, 0.9238795325, 0>;
#declare KF_Transform = transform { matrix <-0.7071067812, 0, -0.7071067812,  0, 1, 0,  0.7071067812, 0, -0.7071067812,  1.85, 0.95, 0.75> }
#declare KF_Camera_Location = <1.0925, 3.125, 5.325>;
#declare KF_Camera_Look_At = <1.85, 0.95, 0.75>;
#declare KF_Camera_Sky = <-0.9233248344, -0.3829110453, 0.029161303>;
#declare KF_Camera_Angle = 67.1328849262;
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
