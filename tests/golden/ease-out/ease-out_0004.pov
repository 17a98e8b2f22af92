// Frame 4 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 4;
#declare KF_Frame_Count = 11;
#declare KF_Time = 1;
#declare KF_Position = <-0.1455988465, 0.3145598846, 0>;
#declare KF_Orientation = <0.9943213981, 0, -0.0995571512, 0.0375942931>;
#declare KF_Transform = transform { matrix <0.9773500855, 0.0747616202, 0.1979836115,  -0.0747616202, 0.9971733383, -0.0074855614,  -0.1979836115, -0.0074855614, 0.9801767473,  -0.1455988465, 0.3145598846, 0> }
#declare KF_Camera_Location = <2.4783605339, 2.1585234157, -6.1053897656>;
#declare KF_Camera_Look_At = <-0.1455988465, 0.3145598846, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 52.071261223;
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
