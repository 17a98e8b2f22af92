// Frame 18 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 18;
#declare KF_Frame_Count = 19;
#declare KF_Time = 4.5;
#declare KF_glider_Position = <2.4, 2.2, 0.4>;
#declare KF_glider_Orientation = <0.9961946981, 0.0871557427, 0, 0>;
#declare KF_glider_Transform = transform { matrix <1, 0, 0,  0, 0.984807753, 0.1736481777,  0, -0.1736481777, 0.984807753,  2.4, 2.2, 0.4> }
#declare KF_glider_Radius = 0.7;
#declare KF_ball_Position = <3.5, 1.2, 0.5>;
#declare KF_ball_Orientation = <-0.7071067812, 0, 0, -0.7071067812>;
#declare KF_ball_Transform = transform { matrix <0, 1, 0,  -1, 0, 0,  0, 0, 1,  3.5, 1.2, 0.5> }
#declare KF_ball_Radius = 0.5;
#declare KF_Camera_Location = <7.8394385472, 4.6707368092, -9.9913449196>;
#declare KF_Camera_Look_At = <3.1333333333, 1.5333333333, 0.4666666667>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 43.1806192299;
#declare KF_Camera_Min = <1.8763040059, 3.9953137817, -11.0094732745>;
#declare KF_Camera_Max = <7.8394385472, 4.6707368092, -9.9913449196>;
#declare KF_Object_Radius = 0.7;
#declare KF_Path_Min = <-3.6, 0.5, -0.3>;
#declare KF_Path_Max = <3.5, 2.2, 0.5>;
#declare KF_Path_Center = <-0.05, 1.35, 0.1>;
#declare KF_Path_Radius = 3.5756118358;
#declare KF_Path_Step = 0.3655285367;

#include "scene-two_trail.inc"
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

// glider: the template's KF_Object
object { KF_Template_Object transform { KF_glider_Transform } }

// ball: ball.inc
#declare KF_Object_Radius = 0.5;
#undef KF_Object
#include "ball.inc"
#ifndef (KF_Object)
  #error "ball.inc declares no KF_Object"
#end
object { KF_Object transform { KF_ball_Transform } }
