// The pose and key tables: their columns, numbers as the scenes write them, and each
// key's nearest frame.
#include <string>

#include "keyframe/output/pose_table.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::make_track;

TEST(PoseTable, RowsFollowTheHeaderInTheScenesNumberFormat) {
  EXPECT_EQ(pose_table_header(false),
            "frame,time,x,y,z,qw,qx,qy,qz,camera_x,camera_y,camera_z,look_at_x,look_at_y,"
            "look_at_z,angle,speed,angular_speed\n");
  FrameState frame;
  frame.index = 7;
  frame.time = 0.2333333333333333;
  frame.poses = {{{1.5, -0.0, 1e-12}, {0.5, 0.5, -0.5, 0.5}}};
  frame.camera.location = {3, 2, -1};
  frame.camera.look_at = {1.5, 0, 0};
  frame.camera.angle_degrees = 51.25;
  std::string row;
  append_pose_row(row, frame, 0, {2.5, 90});
  // -0 is 0 and 1e-12 is 0 at ten decimals, as in a scene.
  EXPECT_EQ(row, "7,0.2333333333,1.5,0,0,0.5,0.5,-0.5,0.5,3,2,-1,1.5,0,0,51.25,2.5,90\n");
  row.clear();
  frame.poses[0].position.x = std::nan("");
  EXPECT_THROW(append_pose_row(row, frame, 0, {}), std::logic_error);
}

TEST(KeyTable, GivesEachKeyItsNearestFrame) {
  // 10 fps from t = 0.5: frames at 0.5, 0.6, ... 1.7 (13 frames; the key at 1.79 falls
  // after the last one, the count rounding down, and nearest to frame 13, which is not).
  const Track track = make_track(
      "0.5, 0,0,0, 0,1,0, 0\n0.64, 1,0,0, 0,1,0, 90\n0.66, 2,0,0, 0,1,0, 90\n1.79, 3,1,-2, 1,0,0, "
      "180\n");
  const FrameTiming timing = *frame_timing(0.5, 1.79, 10, 1000);
  ASSERT_EQ(timing.count, 13u);
  std::string table = "key,time,frame,x,y,z,qw,qx,qy,qz\n";
  append_key_rows(table, track, timing, nullptr);
  EXPECT_EQ(table,
            "key,time,frame,x,y,z,qw,qx,qy,qz\n"
            "0,0.5,0,0,0,0,1,0,0,0\n"
            "1,0.64,1,1,0,0,0.7071067812,0,0.7071067812,0\n"
            "2,0.66,2,2,0,0,0.7071067812,0,0.7071067812,0\n"
            "3,1.79,12,3,1,-2,0,1,0,0\n");
}

}  // namespace
}  // namespace keyframe
