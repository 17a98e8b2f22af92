# The live viewer's stage: above load (the plan), output (the scene of `P`) and gltf
# (the glider mesh, --gltf-mesh); nothing below includes it.
kf_stage(view BELOW output gltf
  SOURCES file_watcher.cpp gl_renderer.cpp gl_window.cpp png_image.cpp povray_snapshot.cpp view_projection.cpp
          playback_clock.cpp view_requests.cpp viewed_animation.cpp viewer.cpp viewer_session.cpp
          viewer_window.cpp viewer_loop.cpp viewer_keys.cpp viewer_overlay.cpp reload_report.cpp
  LINK PkgConfig::KF_VIEW_LIBS)
