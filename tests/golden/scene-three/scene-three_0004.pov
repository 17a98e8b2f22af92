// Frame 4 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 4;
#declare KF_Frame_Count = 19;
#declare KF_Time = 1;
#declare KF_ball_Position = <-1.1666666667, 1.1, 0>;
#declare KF_ball_Orientation = <0.8660254038, 0, 0, -0.5>;
#declare KF_ball_Transform = transform { matrix <0.5, -0.8660254038, 0,  0.8660254038, 0.5, 0,  0, 0, 1,  -1.1666666667, 1.1, 0> }
#declare KF_ball_Radius = 0.5;
#declare KF_moon_Position = <-1.7, 1.6, -0.0666666667>;
#declare KF_moon_Orientation = <0.7660444431, 0, 0.6427876097, 0>;
#declare KF_moon_Transform = transform { matrix <0.1736481777, 0, -0.984807753,  0, 1, 0,  0.984807753, 0, 0.1736481777,  -1.7, 1.6, -0.0666666667> }
#declare KF_moon_Radius = 0.25;
#declare KF_crate_Position = <-0.5, 2.5, -1.1>;
#declare KF_crate_Orientation = <0.9238795325, 0.2705980501, 0.2705980501, 0>;
#declare KF_crate_Transform = transform { matrix <0.8535533906, 0.1464466094, -0.5,  0.1464466094, 0.8535533906, 0.5,  0.5, -0.5, 0.7071067812,  -0.5, 2.5, -1.1> }
#declare KF_crate_Radius = 0.6;
#declare KF_Camera_Location = <4.3495494687, 5.1314679404, -12.3011395867>;
#declare KF_Camera_Look_At = <-1.0523809524, 1.5714285714, -0.3238095238>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 37.6623238334;
#declare KF_Camera_Min = <4.3495494687, 4.8619472989, -15.368438891>;
#declare KF_Camera_Max = <9.0723035877, 5.7219602387, -11.3438608044>;
#declare KF_Object_Radius = 0.6;
#declare KF_Path_Min = <-2.5, 0.5, -1.2>;
#declare KF_Path_Max = <3.6, 2.6, 1.4>;
#declare KF_Path_Center = <0.55, 1.55, 0.1>;
#declare KF_Path_Radius = 3.3249060137;
#declare KF_Path_Step = 0.6148622249;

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

// ball: ball.inc
#declare KF_Object_Radius = 0.5;
#undef KF_Object
#include "ball.inc"
#ifndef (KF_Object)
  #error "ball.inc declares no KF_Object"
#end
object { KF_Object transform { KF_ball_Transform } }

// moon: moon.inc
#declare KF_Object_Radius = 0.25;
#undef KF_Object
#include "moon.inc"
#ifndef (KF_Object)
  #error "moon.inc declares no KF_Object"
#end
object { KF_Object transform { KF_moon_Transform } }

// crate: crate.inc
#declare KF_Object_Radius = 0.6;
#undef KF_Object
#include "crate.inc"
#ifndef (KF_Object)
  #error "crate.inc declares no KF_Object"
#end
object { KF_Object transform { KF_crate_Transform } }
