// Frame 5 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 5;
#declare KF_Frame_Count = 17;
#declare KF_Time = 1.25;
#declare KF_Position = <0, 0.625, 0>;
#declare KF_Orientation = <-0.0612440756, 0.9268209483, 0.3688543204, -0.0346205608>;
#declare KF_Transform = transform { matrix <0.7254958141, 0.6879644306, -0.0189938383,  0.6794832136, -0.720391307, -0.1390644713,  -0.1093544058, 0.0879846976, -0.9901011599,  0, 0.625, 0> }
#declare KF_Camera_Location = <2.7474253945, 2.4420805622, -6.1053897656>;
#declare KF_Camera_Look_At = <0, 0.625, 0>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.7993277423;
#declare KF_Camera_Min = <2.7474253945, 1.8316169297, -6.1053897656>;
#declare KF_Camera_Max = <2.7474253945, 2.6324476497, -6.1053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <0, 0, 0>;
#declare KF_Path_Max = <0, 1, 0>;
#declare KF_Path_Center = <0, 0.5, 0>;
#declare KF_Path_Radius = 0.5;
#declare KF_Path_Step = 0.125;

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
