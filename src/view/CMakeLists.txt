# The live viewer's stage: above load (the plan), output (the scene of `P`) and gltf
# (the glider mesh, --gltf-mesh); nothing below includes it.
kf_stage(view BELOW output gltf
  SOURCES playback_clock.cpp file_watcher.cpp
  LINK PkgConfig::KF_VIEW_LIBS)
