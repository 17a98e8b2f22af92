// Frame 8 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 8;
#declare KF_Frame_Count = 11;
#declare KF_Time = 2;
#declare KF_Position = <0.6093333333, 0.2390666667, 0>;
#declare KF_Orientation = <0.9917645078, 0, -0.1257323417, 0.0243831749>;
#declare KF_Transform = transform { matrix <0.967193678, 0.0483647348, 0.2493937481,  -0.0483647348, 0.9988109216, -0.0061315073,  -0.2493937481, -0.0061315073, 0.9683827565,  0.6093333333, 0.2390666667, 0> }
#declare KF_Camera_Location = <3.305916888, 2.0757677803, -6.1053897656>;
#declare KF_Camera_Look_At = <0.6093333333, 0.2390666667, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.8975851199;
#declare KF_Camera_Min = <-0.2525746055, 1.9316169297, -6.1053897656>;
#declare KF_Camera_Max = <4.7474253945, 2.4316169297, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0.1, 0>;
#declare KF_Path_Max = <2, 0.6, 0>;
#declare KF_Path_Center = <-0.5, 0.35, 0>;
#declare KF_Path_Radius = 2.5124689053;
#declare KF_Path_Step = 0.851559461;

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
