// Frame 5 of an animation made by keyframe; regenerate it rather than edit it.
#version 3.7;

#declare KF_Frame = 5;
#declare KF_Frame_Count = 17;
#declare KF_Time = 1.25;
#declare KF_Position = <-1.6237066662, 0.4530584922, 0.5941310041>;
#declare KF_Orientation = <0.986289465, 0.1650245173, 0, 0>;
#declare KF_Transform = transform { matrix <1, 0, 0,  0, 0.9455338174, 0.3255238857,  0, -0.3255238857, 0.9455338174,  -1.6237066662, 0.4530584922, 0.5941310041> }
#declare KF_Camera_Location = <1.3153887882, 2.3246732621, -5.5125358026>;
#declare KF_Camera_Look_At = <-1.6237066662, 0.4530584922, 0.5941310041>;
#declare KF_Camera_Sky = <0, 1, 0>;
#declare KF_Camera_Angle = 51.1862023389;
#declare KF_Camera_Min = <0.2474253945, 1.8316169297, -5.9932157578>;
#declare KF_Camera_Max = <5.2474253945, 2.861123899, -4.6053897656>;
#declare KF_Object_Radius = 1;
#declare KF_Path_Min = <-2.5, 0, -0.1683276489>;
#declare KF_Path_Max = <2.5, 1.1906389169, 1.5>;
#declare KF_Path_Center = <0, 0.5953194585, 0.6658361756>;
#declare KF_Path_Radius = 2.7018946211;
#declare KF_Path_Step = 0.7009533897;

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
