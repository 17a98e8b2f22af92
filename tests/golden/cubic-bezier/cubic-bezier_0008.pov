// Frame 8 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 8;
#declare KF_Frame_Count = 11;
#declare KF_Time = 2;
#declare KF_Position = <2.1615573802, 0.083844262, 0>;
#declare KF_Orientation = <0.9838114473, 0, -0.1791842749, -0.0028340267>;
#declare KF_Transform = transform { matrix <0.9357699279, -0.0055762958, 0.3525670816,  0.0055762958, 0.9999839366, 0.001015626,  -0.3525670816, 0.001015626, 0.9357859913,  2.1615573802, 0.083844262, 0> }
#declare KF_Camera_Location = <4.3500813703, 1.9713513321, -6.1053897656>;
#declare KF_Camera_Look_At = <2.1615573802, 0.083844262, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 53.0356495228;
#declare KF_Camera_Min = <-0.2525746055, 1.9316169297, -6.1053897656>;
#declare KF_Camera_Max = <4.7474253945, 2.4316169297, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3.2895157012, 0.0714834595, 0>;
#declare KF_Path_Max = <2.285165405, 0.6289515701, 0>;
#declare KF_Path_Center = <-0.5021751481, 0.3502175148, 0>;
#declare KF_Path_Radius = 2.8012425872;
#declare KF_Path_Step = 1.0791385193;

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
