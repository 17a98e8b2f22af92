// Frame 10 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 10;
#declare KF_Frame_Count = 17;
#declare KF_Time = 2.5;
#declare KF_Position = <0.5333333333, 1.0666666667, 0>;
#declare KF_Orientation = <0.8567165099, 0.1113278239, 0.5036297621, 0>;
#declare KF_Transform = transform { matrix <0.4927141254, 0.112136011, -0.8629358642,  0.112136011, 0.9752122312, 0.1907527696,  0.8629358642, -0.1907527696, 0.4679263566,  0.5333333333, 1.0666666667, 0> }
#declare KF_Camera_Location = <0.5327878424, 5.2259866617, -2.0297347148>;
#declare KF_Camera_Look_At = <0.5333333333, 1.0666666667, 0>;
#declare KF_Camera_Sky = <-0.0001119908, 0.4385629159, 0.8987004819>;
#declare KF_Camera_Angle = 52.3731582335;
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
