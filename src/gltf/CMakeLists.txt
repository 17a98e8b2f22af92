# Debian's libtinygltf-dev: a shared library with its implementation.
kf_stage(gltf BELOW load
  SOURCES glider_mesh.cpp gltf_animation.cpp gltf_mesh_parts.cpp gltf_model.cpp gltf_model_merge.cpp
          gltf_writer.cpp
  LINK TinyGLTF::TinyGLTF)
