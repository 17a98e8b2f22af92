// The ball of examples/scene/scene.txt: a red ball with a white band, so that its spin
// shows, exactly filling its bounding sphere (the frame declares KF_Object_Radius as
// this object's radius before it includes this file).
#declare KF_Object = sphere {
  0, KF_Object_Radius
  texture {
    pigment { gradient y colour_map { [0.00 rgb <0.85, 0.08, 0.06>] [0.42 rgb <0.85, 0.08, 0.06>]
                                      [0.42 rgb 0.92] [0.58 rgb 0.92]
                                      [0.58 rgb <0.85, 0.08, 0.06>] [1.00 rgb <0.85, 0.08, 0.06>] }
              translate -0.5 * y scale 2 * KF_Object_Radius }
    finish { specular 0.5 roughness 0.02 }
  }
}
