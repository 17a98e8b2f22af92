// Frame 9 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 9;
#declare KF_Frame_Count = 17;
#declare KF_Time = 2.25;
#declare KF_Position = <0.1859808131, 1.0805745443, -0.1986481459>;
#declare KF_Orientation = <0.9075729975, 0.1643235574, 0.386405257, 0>;
#declare KF_Transform = transform { matrix <0.7013819547, 0.1269909729, -0.7013819547,  0.1269909729, 0.945995537, 0.2982712471,  0.7013819547, -0.2982712471, 0.6473774917,  0.1859808131, 1.0805745443, -0.1986481459> }
#declare KF_Camera_Location = <2.9398782577, 2.8732922532, -6.2089317683>;
#declare KF_Camera_Look_At = <0.1859808131, 1.0805745443, -0.1986481459>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 52.3846075697;
#declare KF_Camera_Min = <0.2474253945, 1.8316169297, -6.2089317683>;
#declare KF_Camera_Max = <5.2474253945, 2.9443364966, -4.6053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-2.5, 0, -0.1986481459>;
#declare KF_Path_Max = <2.5, 1.2, 1.5>;
#declare KF_Path_Center = <0, 0.6, 0.6506759271>;
#declare KF_Path_Radius = 2.7076468346;
#declare KF_Path_Step = 0.5734819891;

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
