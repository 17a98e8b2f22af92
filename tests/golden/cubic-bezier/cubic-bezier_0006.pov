// Frame 6 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 6;
#declare KF_Frame_Count = 11;
#declare KF_Time = 1.5;
#declare KF_Position = <0.8896501481, 0.2110349852, 0>;
#declare KF_Orientation = <0.9905962411, 0, -0.1354250328, 0.0194717145>;
#declare KF_Transform = transform { matrix <0.9625618257, 0.0385772143, 0.2683030569,  -0.0385772143, 0.9992417047, -0.0052739151,  -0.2683030569, -0.0052739151, 0.963320121,  0.8896501481, 0.2110349852, 0> }
#declare KF_Camera_Location = <3.2860848896, 2.0777509802, -6.1053897656>;
#declare KF_Camera_Look_At = <0.8896501481, 0.2110349852, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 52.592396477;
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
