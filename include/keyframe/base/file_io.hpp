// Kept only for src/view/povray_snapshot.cpp, whose include still names it: reading
// input is base/input_file.hpp now, paths base/file_paths.hpp, atomic writing
// base/atomic_write.hpp and rollback base/created_paths.hpp. Remove it once that
// include names atomic_write.hpp.
#pragma once

#include "keyframe/base/atomic_write.hpp"
