// keyframe's default template: a small glider, a checkered ground, sky and sun.
//
// A template declares KF_Object, the animated object about its own origin, and adds
// the rest of the scene. The frame file declares the KF_ names before including it
// (see docs/templates.md) and then places KF_Object with KF_Transform.
//
// The glider points along +x (red nose), its fin points up along +y (white with a
// red tip) and its wings lie along z: green on +z, blue on -z. It fits in a sphere
// of radius 1 about its origin, the default --object-radius.
//
// KF_Scenery = false leaves out ground, sky and lights (the render test uses it to
// see the object alone).

#ifndef (KF_Scenery)
  #declare KF_Scenery = true;
#end

global_settings { assumed_gamma 1.0 }

#declare KF_Glider_Body = texture { pigment { rgb <0.95, 0.62, 0.12> } finish { specular 0.4 roughness 0.02 } }
#declare KF_Glider_Red = texture { pigment { rgb <0.85, 0.08, 0.06> } finish { specular 0.4 roughness 0.02 } }
#declare KF_Glider_White = texture { pigment { rgb <0.92, 0.92, 0.9> } finish { specular 0.3 } }

#declare KF_Object = union {
  // fuselage, tapering towards the tail, and the nose cone
  cone { <-0.80, 0, 0>, 0.10, <0.50, 0, 0>, 0.16 texture { KF_Glider_Body } }
  sphere { <-0.80, 0, 0>, 0.10 texture { KF_Glider_Body } }
  cone { <0.50, 0, 0>, 0.16, <0.95, 0, 0>, 0.0 texture { KF_Glider_Red } }
  // wings: +z green, -z blue
  box { <-0.20, -0.025, 0>, <0.20, 0.025, 0.85> texture { pigment { rgb <0.10, 0.70, 0.20> } finish { specular 0.3 } } }
  box { <-0.20, -0.025, -0.85>, <0.20, 0.025, 0> texture { pigment { rgb <0.12, 0.30, 0.90> } finish { specular 0.3 } } }
  // tail fin, up (+y), with a red tip
  box { <-0.80, 0, -0.02>, <-0.50, 0.34, 0.02> texture { KF_Glider_White } }
  box { <-0.80, 0.34, -0.02>, <-0.58, 0.45, 0.02> texture { KF_Glider_Red } }
  // tailplane
  box { <-0.80, -0.015, -0.30>, <-0.62, 0.015, 0.30> texture { KF_Glider_White } }
}

#if (KF_Scenery)
  // Scenery sized from the whole path, so that it is the same in every frame.
  #local KF_Reach = KF_Path_Radius + KF_Object_Radius;
  #local KF_Checker = max(1.5 * KF_Object_Radius, KF_Reach / 5);

  // The ground stays just below the lowest point the object reaches.
  #local KF_Ground_Y = KF_Path_Min.y - 1.05 * KF_Object_Radius;
  plane {
    y, KF_Ground_Y
    texture {
      pigment { checker rgb <0.82, 0.84, 0.80>, rgb <0.36, 0.42, 0.38> scale KF_Checker }
      finish { diffuse 0.8 ambient 0.05 }
    }
  }

  sky_sphere {
    pigment {
      gradient y
      color_map { [0.0 rgb <0.72, 0.82, 0.96>] [0.12 rgb <0.42, 0.60, 0.92>] [1.0 rgb <0.15, 0.30, 0.75>] }
    }
  }

  // Haze hides the far checkers, which would only alias into noise.
  // Ground fog thins with height, so the sky above stays clear.
  fog {
    fog_type 2 distance 10 * KF_Reach rgb <0.75, 0.84, 0.96>
    fog_offset KF_Ground_Y fog_alt 0.5 * KF_Reach
  }

  // Sun: high, behind the camera's left shoulder, so shadows fall on the ground in view.
  light_source { KF_Path_Center + <-0.7, 1.6, -1.0> * 8 * KF_Reach rgb <1.0, 0.97, 0.9> * 1.1 }
  // Fill from the other side without shadows, so no face goes black.
  light_source { KF_Path_Center + <1.0, 0.6, -0.5> * 8 * KF_Reach rgb 0.35 shadowless }
#end
