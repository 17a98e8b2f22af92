// keyframe's default template: a small glider, a checkered ground, sky and sun.
//
// A template declares KF_Object, the animated object about its own origin, and adds
// the rest of the scene. The frame file declares the KF_ names before including it
// (see docs/povray.md) and then places KF_Object with KF_Transform.
//
// The glider points along +x (red nose), its fin points up along +y (white with a
// red tip) and its wings lie along z: green on +z, blue on -z. It is scaled to fill
// the sphere of --object-radius about its origin (at the default radius 1, the nose
// is at 0.95 and the wing tips 0.87 from it), so a path of millimetres works with
// --object-radius 1e-4 as well as one of kilometres with the default.
//
// KF_Scenery = false leaves out ground, sky and lights (the render test uses it to
// see the object alone).
//
// With --trail the frame includes the trail before this file (KF_Trail_Points and the
// rest, or a scene file's KF_Trails arrays, docs/povray.md), and each object's path is
// drawn as a thin line through its centre, the part already travelled in orange and
// the rest in cyan, with a small magenta marker at every key.

// The scenery's numbers. The viewer (keyframe-view) reads the block between the two
// marker lines below from the template it is given and draws its window's ground, sky,
// fog, lights and trail with them, so an edit here changes the window as well as
// POV-Ray's frames; a template without the block is drawn with these defaults. Inside
// it only comments, blank lines and `#declare KF_Name = number;` or
// `#declare KF_Name = <x, y, z>;` may stand (docs/viewer.md): keyframe reports any
// other line as an error, since the viewer could not draw what it says.
// keyframe-scenery: begin
// The ground: a checker of these two colours, diffuse and ambient as its finish says.
#declare KF_Ground_Light = <0.82, 0.84, 0.80>;
#declare KF_Ground_Dark = <0.36, 0.42, 0.38>;
#declare KF_Ground_Diffuse = 0.8;
#declare KF_Ground_Ambient = 0.05;
// Its height: this many object radii below the path's lowest point, and below the
// camera's lowest by the second.
#declare KF_Ground_Below_Path = 1.05;
#declare KF_Ground_Below_Camera = 0.1;
// The squares' rule (below): the finest at least this many largest steps a frame
// across, each level this many times the last, squares about 1 / KF_Square_Distance of
// their distance from the camera, enough levels to reach KF_Square_Reach times the
// camera's height or view, and each level alone up to this share of its distances.
#declare KF_Square_Steps = 2;
#declare KF_Square_Growth = 4;
#declare KF_Square_Distance = 8;
#declare KF_Square_Reach = 60;
#declare KF_Square_Blend = 0.75;
// The sky's gradient, from the horizon up: KF_Sky_Band at KF_Sky_Band_At of the way.
#declare KF_Sky_Horizon = <0.72, 0.82, 0.96>;
#declare KF_Sky_Band = <0.42, 0.60, 0.92>;
#declare KF_Sky_Band_At = 0.12;
#declare KF_Sky_Zenith = <0.15, 0.30, 0.75>;
// Ground fog: its colour, and its distance in fog heights.
#declare KF_Fog_Colour = <0.75, 0.84, 0.96>;
#declare KF_Fog_Distance = 20;
// The sun and the fill light: where they shine from, seen from the path's centre.
#declare KF_Sun_Direction = <-0.7, 1.6, -1.0>;
#declare KF_Sun_Colour = <1.0, 0.97, 0.9>;
#declare KF_Sun_Brightness = 1.1;
#declare KF_Fill_Direction = <1.0, 0.6, -0.5>;
#declare KF_Fill_Colour = 0.35;
// The trail (--trail): travelled, ahead, and the keys' markers.
#declare KF_Trail_Travelled_Colour = <1.0, 0.42, 0.08>;
#declare KF_Trail_Ahead_Colour = <0.05, 0.8, 1.0>;
#declare KF_Trail_Key_Colour = <0.95, 0.12, 0.75>;
// keyframe-scenery: end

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
  scale KF_Object_Radius
}

#if (KF_Scenery)
  // The camera may travel with the object, so the scenery is sized from the object
  // and the camera, not from the whole path: a ground pattern scaled to a path of
  // 1e5 would fill a close view with one square, and motion would not show.
  #local KF_R = KF_Object_Radius;

  // The ground stays just below the lowest point the object reaches, and below every
  // place the camera goes (a camera under the ground would see nothing).
  #local KF_Ground_Y = min(KF_Path_Min.y - KF_Ground_Below_Path * KF_R, KF_Camera_Min.y - KF_Ground_Below_Camera * KF_R);
  // The camera's height above it, and how far it looks: the squares and the fog
  // scale with these, not with the path.
  #local KF_Height = max(KF_Camera_Location.y - KF_Ground_Y, KF_R);
  #local KF_View = vlength(KF_Camera_Look_At - KF_Camera_Location);
  // What the lens makes of distance: a telephoto (a far `track` camera zooming in)
  // shows a far square as large as the default lens shows a near one.
  #local KF_Zoom = 2 * tan(radians(KF_Camera_Angle) / 2);

  // A checker at every scale, each used at the distance where it reads best: squares
  // about an eighth of their distance from the camera (through the default lens), so
  // that they span some 40 to 80 pixels of a 480-line image, near the object and far
  // below a high flight alike. Level L has squares 4^L times the finest, from 8 times
  // their size away: the default camera, 7 radii from the object, sees the ground
  // about it in the first level, and the change to the next lies well behind it. The
  // finest squares are as large as the object, or twice the farthest it moves in a
  // frame, if that is more: ground that passes by more than half a square a frame only
  // flickers. (Smaller squares would read as well but cost antialiasing: every edge in
  // view is supersampled.)
  #local KF_Finest = max(KF_R, KF_Square_Steps * KF_Path_Step);
  #local KF_Levels = max(1, ceil(ln(KF_Square_Reach * max(KF_Height, KF_View) * KF_Zoom / KF_Finest) / ln(KF_Square_Growth)));
  #local KF_CX = KF_Camera_Location.x;
  #local KF_CY = KF_Camera_Location.y;
  #local KF_CZ = KF_Camera_Location.z;
  plane {
    y, KF_Ground_Y
    texture {
      pigment {
        function {
          min(1, ln(max(1, KF_Zoom * sqrt((x - KF_CX) * (x - KF_CX) + (y - KF_CY) * (y - KF_CY) + (z - KF_CZ) * (z - KF_CZ))
                           / (KF_Square_Distance * KF_Finest))) / ln(KF_Square_Growth) / KF_Levels)
        }
        pigment_map {
          #local KF_L = 0;
          #while (KF_L <= KF_Levels)
            // Each level alone over most of its distances, blending into the next only
            // over the last quarter: a crisp checker, with no hard seam.
            #local KF_Checker = pigment {
              checker rgb KF_Ground_Light, rgb KF_Ground_Dark
              // Half a square up: the plane cuts the pattern mid-cell, not on a
              // boundary where rounding would speckle it.
              translate 0.5 * y scale KF_Finest * pow(KF_Square_Growth, KF_L) translate KF_Ground_Y * y
            }
            [KF_L / KF_Levels KF_Checker]
            [(KF_L + KF_Square_Blend) / KF_Levels KF_Checker]
            #local KF_L = KF_L + 1;
          #end
        }
      }
      finish { diffuse KF_Ground_Diffuse ambient KF_Ground_Ambient }
    }
  }

  sky_sphere {
    pigment {
      gradient y
      color_map { [0.0 rgb KF_Sky_Horizon] [KF_Sky_Band_At rgb KF_Sky_Band] [1.0 rgb KF_Sky_Zenith] }
    }
  }

  // Haze towards the horizon, where even the scaled squares are foreshortened into
  // noise; ground fog thins with height, so the sky above and the object stay clear.
  fog {
    fog_type 2 distance KF_Fog_Distance * max(KF_Height, KF_View / 2) rgb KF_Fog_Colour
    fog_offset KF_Ground_Y fog_alt max(KF_Height, KF_View / 2)
  }

  // Sun: high, behind the camera's left shoulder, so shadows fall on the ground in
  // view; parallel, so it lights every part of a long path from the same side.
  #local KF_Reach = KF_Path_Radius + KF_R + vlength(KF_Camera_Max - KF_Camera_Min);
  light_source {
    KF_Path_Center + KF_Sun_Direction * 8 * KF_Reach rgb KF_Sun_Colour * KF_Sun_Brightness
    parallel point_at KF_Path_Center
  }
  // Fill from the other side without shadows, so no face goes black.
  light_source {
    KF_Path_Center + KF_Fill_Direction * 8 * KF_Reach rgb KF_Fill_Colour shadowless
    parallel point_at KF_Path_Center
  }
#end

#if (defined(KF_Trail_Points) | defined(KF_Trails))
  // Thin on screen at any scale and through any lens: every radius is its point's
  // distance from the camera times the world size of one pixel at unit distance.
  // KF_Camera_Angle spans the image's width; a 640-wide image (4:3, 480 lines) is the
  // measure: the line is 1.5 of its pixels across, a key's marker 6.
  #local KF_Pixel = 2 * tan(radians(KF_Camera_Angle) / 2) / 640;
  #local KF_Line = 0.75 * KF_Pixel;
  #local KF_Marker = 3 * KF_Pixel;
  // Lit by its own emission alone, so it reads the same in sun and in shade, and
  // nothing in the scene changes it but fog.
  #local KF_Trail_Finish = finish { emission 1 diffuse 0 ambient 0 specular 0 }
  #local KF_Trail_Travelled = texture { pigment { rgb KF_Trail_Travelled_Colour } finish { KF_Trail_Finish } }
  #local KF_Trail_Ahead = texture { pigment { rgb KF_Trail_Ahead_Colour } finish { KF_Trail_Finish } }
  #local KF_Trail_Key = texture { pigment { rgb KF_Trail_Key_Colour } finish { KF_Trail_Finish } }

  // From A to B: a cone between their radii, and a sphere at B that rounds the joint
  // with the next piece. A piece shorter than a millionth of its width is left to the
  // spheres (POV-Ray refuses a cone whose ends coincide).
  #macro KF_Trail_Piece(KF_A, KF_B, KF_Texture)
    #local KF_RA = KF_Line * vlength(KF_A - KF_Camera_Location);
    #local KF_RB = KF_Line * vlength(KF_B - KF_Camera_Location);
    #if (KF_RB > 0)
      #if (vlength(KF_B - KF_A) > 1e-6 * max(KF_RA, KF_RB))
        cone { KF_A, KF_RA, KF_B, KF_RB texture { KF_Texture } }
      #end
      sphere { KF_B, KF_RB texture { KF_Texture } }
    #end
  #end

  // One object's trail: its points at their times, split where it is now (KF_Here),
  // and its keys.
  #macro KF_Trail_Draw(KF_Points, KF_Times, KF_Keys, KF_Here)
    union {
      // The first point is the first frame's: travelled in every frame.
      KF_Trail_Piece(KF_Points[0], KF_Points[0], KF_Trail_Travelled)
      #local KF_I = 1;
      #while (KF_I < dimension_size(KF_Points, 1))
        #local KF_A = KF_Points[KF_I - 1];
        #local KF_B = KF_Points[KF_I];
        #if (KF_Times[KF_I] <= KF_Time)
          KF_Trail_Piece(KF_A, KF_B, KF_Trail_Travelled)
        #elseif (KF_Times[KF_I - 1] >= KF_Time)
          KF_Trail_Piece(KF_A, KF_B, KF_Trail_Ahead)
        #else
          // The object is between two samples (a long run's trail is sampled more
          // sparsely than its frames): the colour changes where it is.
          KF_Trail_Piece(KF_A, KF_Here, KF_Trail_Travelled)
          KF_Trail_Piece(KF_Here, KF_B, KF_Trail_Ahead)
        #end
        #local KF_I = KF_I + 1;
      #end
      #local KF_I = 0;
      #while (KF_I < dimension_size(KF_Keys, 1))
        #local KF_D = vlength(KF_Keys[KF_I] - KF_Camera_Location);
        #if (KF_D > 0)
          sphere { KF_Keys[KF_I], KF_Marker * KF_D texture { KF_Trail_Key } }
        #end
        #local KF_I = KF_I + 1;
      #end
      // A shadow or a reflection would change pixels away from the trail itself.
      no_shadow
      no_reflection
    }
  #end

  #ifdef (KF_Trails)
    // A scene file's: every object's trail, each split where that object is.
    #local KF_T = 0;
    #while (KF_T < KF_Trails)
      KF_Trail_Draw(KF_Trails_Points[KF_T], KF_Trails_Times[KF_T], KF_Trails_Keys[KF_T], KF_Trails_Position[KF_T])
      #local KF_T = KF_T + 1;
    #end
  #else
    KF_Trail_Draw(KF_Trail_Points, KF_Trail_Times, KF_Trail_Keys, KF_Position)
  #end
#end
