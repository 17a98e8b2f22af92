// Frame 3 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 3;
#declare KF_Frame_Count = 11;
#declare KF_Time = 0.75;
#declare KF_Position = <-0.7740701626, 0.3774070163, 0>;
#declare KF_Orientation = <0.9957930875, 0, -0.0776998954, 0.0485680265>;
#declare KF_Transform = transform { matrix <0.9832077461, 0.0967274101, 0.1547460376,  -0.0967274101, 0.9952822936, -0.0075474612,  -0.1547460376, -0.0075474612, 0.9879254525,  -0.7740701626, 0.3774070163, 0> }
#declare KF_Camera_Location = <1.8613565806, 2.2202238111, -6.1053897656>;
#declare KF_Camera_Look_At = <-0.7740701626, 0.3774070163, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 52.0440645306;
#declare KF_Camera_Min = <-0.2525746055, 1.9316169297, -6.1053897656>;
#declare KF_Camera_Max = <4.7474253945, 2.4316169297, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0.1, 0>;
#declare KF_Path_Max = <2, 0.6, 0>;
#declare KF_Path_Center = <-0.5, 0.35, 0>;
#declare KF_Path_Radius = 2.5124689053;
#declare KF_Path_Step = 0.8068650892;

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
