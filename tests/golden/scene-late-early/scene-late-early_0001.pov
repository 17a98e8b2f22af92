// Frame 1 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 1;
#declare KF_Frame_Count = 17;
#declare KF_Time = 0.25;
#declare KF_early_Position = <-2.6666666667, 1.1, 0.8333333333>;
#declare KF_early_Orientation = <0.9990482216, 0.0436193874, 0, 0>;
#declare KF_early_Transform = transform { matrix <1, 0, 0,  0, 0.9961946981, 0.0871557427,  0, -0.0871557427, 0.9961946981,  -2.6666666667, 1.1, 0.8333333333> }
#declare KF_early_Radius = 1;
#declare KF_late_Position = <-1, 0.5, -2>;
#declare KF_late_Orientation = <1, 0, 0, 0>;
#declare KF_late_Transform = transform { matrix <1, 0, 0,  0, 1, 0,  0, 0, 1,  -1, 0.5, -2> }
#declare KF_late_Radius = 0.5;
#declare KF_Camera_Location = <5.5436112039, 5.7173190876, -16.9746872584>;
#declare KF_Camera_Look_At = <-1.8333333333, 0.8, -0.5833333333>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 33.8990828705;
#declare KF_Camera_Min = <5.0719000945, 4.9028436176, -17.7173761112>;
#declare KF_Camera_Max = <8.4397728464, 5.9152128334, -13.7884470763>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-3, 0.5, -2.5>;
#declare KF_Path_Max = <3, 1.6, 1>;
#declare KF_Path_Center = <0, 1.05, -0.75>;
#declare KF_Path_Radius = 3.4734708866;
#declare KF_Path_Step = 0.5153882032;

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

#declare KF_Template_Object = KF_Object;

// early: the template's KF_Object
object { KF_Template_Object transform { KF_early_Transform } }

// late: ball.inc
#declare KF_Object_Radius = 0.5;
#undef KF_Object
#include "ball.inc"
#ifndef (KF_Object)
  #error "ball.inc declares no KF_Object"
#end
object { KF_Object transform { KF_late_Transform } }
