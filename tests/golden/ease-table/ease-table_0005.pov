// Frame 5 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 5;
#declare KF_Frame_Count = 11;
#declare KF_Time = 1.25;
#declare KF_Position = <-1.6204887777, 0.4620488778, 0>;
#declare KF_Orientation = <0.9968303195, 0, -0.0481914583, 0.0633000584>;
#declare KF_Transform = transform { matrix <0.9873413719, 0.1261988349, 0.0960774135,  -0.1261988349, 0.9919862052, -0.0061010442,  -0.0960774135, -0.0061010442, 0.9953551667,  -1.6204887777, 0.4620488778, 0> }
#declare KF_Camera_Location = <1.3275010134, 2.2736093678, -6.1053897656>;
#declare KF_Camera_Look_At = <-1.6204887777, 0.4620488778, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.2714145236;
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
