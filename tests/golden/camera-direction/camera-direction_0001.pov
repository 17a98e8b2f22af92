// Frame 1 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 1;
#declare KF_Frame_Count = 17;
#declare KF_Time = 0.25;
#declare KF_Position = <-2.2166666667, 0.1333333333, 1.25>;
#declare KF_Orientation = <0.998704598, 0.0508834536, 0, 0>;
#declare KF_Transform = transform { matrix <1, 0, 0,  0, 0.9948217483, 0.1016350782,  0, -0.1016350782, 0.9948217483,  -2.2166666667, 0.1333333333, 1.25> }
#declare KF_Camera_Location = <-2.2164766524, 4.3253035147, -0.8451616956>;
#declare KF_Camera_Look_At = <-2.2166666667, 0.1333333333, 1.25>;
#declare KF_Camera_Sky = <-0.0000000064, 0.4470730308, 0.8944974595>;
#declare KF_Camera_Angle = 51.7805636267;
#declare KF_Camera_Min = <-2.5, 4.1922235337, -2.0597708482>;
#declare KF_Camera_Max = <2.5, 5.2496834588, -0.5961117668>;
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
