// Frame 4 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 4;
#declare KF_Frame_Count = 11;
#declare KF_Time = 1;
#declare KF_Position = <-1.1735873657, 0.4173587366, 0>;
#declare KF_Orientation = <0.9964178767, 0, -0.0637802272, 0.0555292502>;
#declare KF_Transform = transform { matrix <0.98569717, 0.1106606751, 0.127103517,  -0.1106606751, 0.9938330047, -0.0070833364,  -0.127103517, -0.0070833364, 0.9918641652,  -1.1735873657, 0.4173587366, 0> }
#declare KF_Camera_Location = <1.72754677, 2.2336047921, -6.1053897656>;
#declare KF_Camera_Look_At = <-1.1735873657, 0.4173587366, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.3909066696;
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
