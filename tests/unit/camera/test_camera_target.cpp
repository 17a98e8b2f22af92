// Several objects filmed by one camera: the aim, the reach and its envelope, and every
// mode's views checked from the outside (the frustum from each view's location, look_at,
// sky and angle; the aim and the reach from the members' positions), with expectations
// computed here, not by the camera code.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keyframe/camera/camera.hpp"
#include "keyframe/camera/framing.hpp"
#include "keyframe/input/camera_keys.hpp"
#include "track_support.hpp"

namespace keyframe {
namespace {

using test::near_vec;
using test::track_from;

constexpr double kFps = 30;
constexpr double kShareTolerance = 1e-9;
const MotionBlur kBlur{3, 0.5};

struct Key {
  double t;
  Vec3 p;
};

struct MemberSpec {
  std::string name;
  std::vector<Key> keys;
  double radius = 1;
  double weight = 1;
};

std::string key_text(const std::vector<Key>& keys, double scale) {
  std::string text;
  char line[200];
  for (const Key& k : keys) {
    std::snprintf(line, sizeof line, "%.17g, %.17g,%.17g,%.17g, 0,1,0,0\n", k.t, k.p.x * scale,
                  k.p.y * scale, k.p.z * scale);
    text += line;
  }
  return text;
}

// The members' tracks and curves, which the target refers to: it stays where it is made.
class Group {
 public:
  Group(const std::vector<MemberSpec>& specs, double scale) {
    for (const MemberSpec& spec : specs) {
      tracks_.push_back(std::make_unique<Track>(track_from(key_text(spec.keys, scale))));
      curves_.push_back(std::make_unique<Interpolator>(*tracks_.back(), InterpolationOptions{}));
      members_.push_back({spec.name, curves_.back().get(), spec.radius * scale, spec.weight});
    }
    target_.emplace(members_);
  }
  Group(const Group&) = delete;
  const CameraTarget& target() const { return *target_; }
  const Interpolator& curve(std::size_t i) const { return *curves_[i]; }

 private:
  std::vector<std::unique_ptr<Track>> tracks_;
  std::vector<std::unique_ptr<Interpolator>> curves_;
  std::vector<TargetMember> members_;
  std::optional<CameraTarget> target_;
};

// Written out here: the weighted mean of the framed origins, and the radius about it
// that holds every framed sphere.
Vec3 expected_aim(const CameraTarget& target, const std::vector<Vec3>& p) {
  Vec3 sum;
  double total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    sum = sum + p[i] * target.members()[i].weight;
    total += target.members()[i].weight;
  }
  return sum * (1 / total);
}

double expected_reach(const CameraTarget& target, const std::vector<Vec3>& p, Vec3 aim) {
  double reach = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (target.members()[i].weight > 0) {
      reach = std::max(reach, length(p[i] - aim) + target.members()[i].radius);
    }
  }
  return reach;
}

// How far inside the view's frustum a sphere is: the least signed distance of its
// centre from the four side planes, less its radius (>= 0: wholly in view). The planes
// from the view alone: the axis to look_at, up from the sky, the horizontal half angle
// angle / 2 and the vertical one from the aspect.
double frustum_clearance(const CameraView& view, double aspect, Vec3 centre, double radius) {
  const Vec3 w = normalized(view.look_at - view.location);
  const Vec3 right = normalized(cross(view.sky, w));
  const Vec3 up = cross(w, right);
  const double half_h = degrees_to_radians(view.angle_degrees) / 2;
  const double half_v = std::atan(std::tan(half_h) / aspect);
  const Vec3 x = centre - view.location;
  double clearance = INFINITY;
  for (double side : {-1.0, 1.0}) {
    clearance =
        std::min(clearance, dot(x, w * std::sin(half_h) + right * (side * std::cos(half_h))));
    clearance = std::min(clearance, dot(x, w * std::sin(half_v) + up * (side * std::cos(half_v))));
  }
  return clearance - radius;
}

// The share of the image height a sphere of `radius` about `centre` fills in the view,
// from the view's own angle.
double height_share(const CameraView& view, double aspect, Vec3 centre, double radius) {
  const double d = length(centre - view.location);
  const double half_v = std::atan(std::tan(degrees_to_radians(view.angle_degrees) / 2) / aspect);
  return radius / (std::sqrt(d * d - radius * radius) * std::tan(half_v));
}

// The share of the image the framed members reach from its centre, as --framing counts
// it (the larger of the height's share and the width's), from points on each sphere: a
// lower bound of the exact extent, within 0.2 % of it (points 5.6 degrees apart).
double extent_share(const CameraView& view, double aspect, const CameraTarget& target,
                    const std::vector<Vec3>& p) {
  const Vec3 w = normalized(view.look_at - view.location);
  const Vec3 right = normalized(cross(view.sky, w));
  const Vec3 up = cross(w, right);
  const double tan_h = std::tan(degrees_to_radians(view.angle_degrees) / 2);
  const double tan_v = tan_h / aspect;
  double share = 0;
  for (std::size_t m : target.framed()) {
    for (int a = 0; a < 64; ++a) {
      for (int b = 0; b <= 32; ++b) {
        const double theta = kPi * b / 32, phi = 2 * kPi * a / 64;
        const Vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                     std::sin(theta) * std::sin(phi)};
        const Vec3 q = p[m] + n * target.members()[m].radius - view.location;
        const double z = dot(q, w);
        share = std::max(
            {share, std::fabs(dot(q, up) / z) / tan_v, std::fabs(dot(q, right) / z) / tan_h});
      }
    }
  }
  return share;
}

double second_difference(const std::vector<Vec3>& c, std::size_t i) {
  return length(c[i + 1] - c[i] * 2 + c[i - 1]);
}

struct Filmed {
  std::vector<Vec3> locations;  // the frames'
  std::vector<double> radii;    // the radius framed at each frame: max(R_s, R)
  double largest_ratio = 0;     // of the second difference to the radius framed
  double least_share = 1;       // of the members' extent to the framing
  double largest_share = 0;
  std::vector<double> zooms;     // the frames' lens, as log tan(angle / 2)
  double largest_zoom_bend = 0;  // its largest second difference
};

// Every view of the clip, frames and sub-frames (a planner of their own, as a run
// takes them), checked from the outside.
Filmed film(const CameraTarget& target, const CameraSettings& settings,
            const CameraPath* keyed = nullptr, const std::string& label = "") {
  const FrameTiming timing = *frame_timing(target.start_time(), target.end_time(), kFps, 1000000);
  const PathBounds bounds = sample_path_bounds(target, timing);
  CameraPlanner planner(target, timing, settings, bounds, keyed, kBlur);
  CameraPlanner subframes = planner;
  std::optional<ReachEnvelope> envelope;
  if (settings.smooth_seconds > 0) envelope.emplace(target, settings.smooth_seconds, kFps);
  const double aspect = settings.aspect();
  const double share = height_fraction(settings.framing, aspect);
  TargetSampler sampler(target), subframe_sampler(target);
  Filmed filmed;
  auto check = [&](double t, const std::vector<Vec3>& p, const CameraView& view) {
    const Vec3 aim = expected_aim(target, p);
    const double reach = expected_reach(target, p, aim);
    const double scale = std::max(1.0, length(aim) + reach);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (target.members()[i].weight == 0) continue;
      EXPECT_GE(frustum_clearance(view, aspect, p[i], target.members()[i].radius), -1e-9 * scale)
          << label << " member " << i << " t = " << t;
    }
    if (settings.mode == CameraMode::fixed) return 0.0;
    EXPECT_TRUE(near_vec(view.look_at, aim, 1e-12 * scale)) << label << " t = " << t;
    const double planned = envelope && target.is_group() ? envelope->at(t) : reach;
    const double framed = std::max(planned, reach);
    // The members' own extent never passes --framing (the lens frames it, no less than
    // the planned share of the group's sphere's lens), and the group's sphere never falls
    // inside it: the lens is no narrower than the extent, nor wider than the sphere's.
    const double extent = extent_share(view, aspect, target, p);
    EXPECT_LE(extent, settings.framing + kShareTolerance) << label << " t = " << t;
    EXPECT_GE(height_share(view, aspect, aim, framed), share - kShareTolerance)
        << label << " t = " << t;
    if (!target.is_group()) {
      EXPECT_NEAR(height_share(view, aspect, aim, framed), share, kShareTolerance);
    }
    filmed.least_share = std::min(filmed.least_share, extent / settings.framing);
    filmed.largest_share = std::max(filmed.largest_share, extent / settings.framing);
    return framed;
  };
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double t = timing.time(i);
    const std::vector<Vec3>& p = sampler.positions(t);
    const CameraView view = planner.view(t, p);
    filmed.radii.push_back(check(t, p, view));
    filmed.locations.push_back(view.location);
    filmed.zooms.push_back(std::log(std::tan(degrees_to_radians(view.angle_degrees) / 2)));
    for (int k = 0; k < kBlur.subframes; ++k) {
      const double ts = subframe_time(timing, i, kBlur, k);
      const std::vector<Vec3>& ps = subframe_sampler.positions(ts);
      check(ts, ps, subframes.view(ts, ps));
    }
  }
  for (std::size_t i = 1; i + 1 < filmed.zooms.size(); ++i) {
    filmed.largest_zoom_bend =
        std::max(filmed.largest_zoom_bend,
                 std::fabs(filmed.zooms[i + 1] - 2 * filmed.zooms[i] + filmed.zooms[i - 1]));
  }
  // `fixed` frames no radius (its lens is the nominal one): no ratio to take.
  for (std::size_t i = 1; settings.mode != CameraMode::fixed && i + 1 < filmed.locations.size();
       ++i) {
    filmed.largest_ratio =
        std::max(filmed.largest_ratio, second_difference(filmed.locations, i) / filmed.radii[i]);
  }
  return filmed;
}

// Two members flying apart, crossing, orbiting each other; a third beside each.
std::vector<MemberSpec> apart() {
  return {{"a", {{0, {0, 0, 0}}, {3, {-6, 1, 0}}}, 0.5},
          {"b", {{0, {0.5, 0, 0}}, {1, {2, 0, 0.5}}, {3, {8, -1, 2}}}, 0.3}};
}
std::vector<MemberSpec> crossing() {
  return {{"a", {{0, {-5, 0, 0}}, {2, {5, 0.5, 0}}}, 1},
          {"b", {{0, {5, 0, 1}}, {2, {-5, 0, -1}}}, 0.5}};
}
std::vector<MemberSpec> orbiting() {
  std::vector<MemberSpec> specs{{"a", {}, 0.6}, {"b", {}, 0.4}};
  for (int k = 0; k <= 24; ++k) {
    const double t = k / 6.0, phase = 1.7 * t;
    const Vec3 centre{2 * t, 0.3 * t, 0};
    specs[0].keys.push_back({t, centre + Vec3{3 * std::cos(phase), 0, 3 * std::sin(phase)}});
    specs[1].keys.push_back({t, centre - Vec3{2 * std::cos(phase), 0, 2 * std::sin(phase)}});
  }
  return specs;
}
std::vector<MemberSpec> with_third(std::vector<MemberSpec> specs) {
  specs.push_back({"c", {{0.5, {0, 3, 0}}, {2.5, {1, -2, 4}}}, 0.2, 2});
  return specs;
}

std::vector<std::vector<MemberSpec>> scenarios() {
  return {apart(),
          crossing(),
          orbiting(),
          with_third(apart()),
          with_third(crossing()),
          with_third(orbiting())};
}

// A keyed camera far from every scenario (lines `t, x, y, z`).
CameraPath keyed_far_away(double scale) {
  std::string text;
  char line[160];
  for (const Key& k : std::vector<Key>{{0, {-20, 30, -60}}, {4, {40, 20, -70}}}) {
    std::snprintf(line, sizeof line, "%.17g, %.17g,%.17g,%.17g\n", k.t, k.p.x * scale,
                  k.p.y * scale, k.p.z * scale);
    text += line;
  }
  Diagnostics diagnostics("cam.txt");
  return *build_camera_path(parse_camera_keys(text, diagnostics), TranslationMode::linear,
                            diagnostics);
}

TEST(CameraTarget, OneFramedMemberGivesTheOneObjectViewsBitForBit) {
  // Beside members of weight 0 (in the scene, not framed), in every mode, with a blur.
  const char* const paths[] = {
      "0, -2.5,0,1.5, 0,1,0,0\n1.5, -0.8,0.8,0, 1,0,0,35\n3, 1.2,1.2,0, 0,1,0,90\n",
      "0, 0,0,0, 0,1,0,0\n1.5, 150,20,100, 0,1,0,0\n3, 300,0,-50, 0,1,0,0\n",
      "0, 1,2,3, 0,1,0,0\n"};
  const CameraPath keyed = keyed_far_away(10);
  for (const char* keys : paths) {
    const Track track = track_from(keys);
    const Interpolator object(track, {});
    // Over the same clip (a longer one is another clip: its camera holds on longer).
    std::vector<Key> other_keys{{track.start_time(), {50, 0, 0}}};
    if (track.size() > 1) other_keys.push_back({track.end_time(), {-80, 40, 9}});
    const Track other_track = track_from(key_text(other_keys, 1));
    const Interpolator other(other_track, {});
    const CameraTarget single = CameraTarget::single(object, 0.7);
    const CameraTarget group(
        {{"far", &other, 3, 0}, {"glider", &object, 0.7, 2.5}, {"near", &other, 0.1, 0}});
    const FrameTiming timing = *frame_timing(track.start_time(), track.end_time(), kFps, 1000);
    for (CameraMode mode : {CameraMode::frame, CameraMode::chase, CameraMode::track,
                            CameraMode::fixed, CameraMode::path}) {
      CameraSettings settings;
      settings.mode = mode;
      settings.object_radius = 0.7;
      const CameraPath* path = mode == CameraMode::path ? &keyed : nullptr;
      CameraPlanner a(single, timing, settings, sample_path_bounds(single, timing), path, kBlur);
      CameraPlanner b(group, timing, settings, sample_path_bounds(group, timing), path, kBlur);
      EXPECT_TRUE(near_vec(a.location_min(), b.location_min(), 0));
      EXPECT_TRUE(near_vec(a.location_max(), b.location_max(), 0));
      EXPECT_TRUE(b.small_members().empty());
      TargetSampler sa(single), sb(group);
      for (std::uint64_t i = 0; i < timing.count; ++i) {
        const double t = timing.time(i);
        const CameraView va = a.view(t, sa.positions(t)), vb = b.view(t, sb.positions(t));
        EXPECT_TRUE(near_vec(va.location, vb.location, 0)) << keys << " frame " << i;
        EXPECT_TRUE(near_vec(va.look_at, vb.look_at, 0));
        EXPECT_TRUE(near_vec(va.sky, vb.sky, 0));
        EXPECT_EQ(va.angle_degrees, vb.angle_degrees);
      }
    }
  }
}

TEST(CameraTarget, EveryFramedSphereIsInViewAndTheGroupFillsTheFraming) {
  for (double scale : {1e-3, 1.0, 1e5}) {
    const CameraPath keyed = keyed_far_away(scale);
    int n = 0;
    for (const std::vector<MemberSpec>& specs : scenarios()) {
      const Group group(specs, scale);
      ++n;
      for (CameraMode mode : {CameraMode::frame, CameraMode::chase, CameraMode::track,
                              CameraMode::fixed, CameraMode::path}) {
        for (double smooth : {0.5, 0.0}) {
          CameraSettings settings;
          settings.mode = mode;
          settings.smooth_seconds = smooth;
          const std::string label = "scenario " + std::to_string(n) + " mode " +
                                    std::to_string(static_cast<int>(mode)) + " scale " +
                                    std::to_string(scale) + " smooth " + std::to_string(smooth);
          const Filmed filmed =
              film(group.target(), settings, mode == CameraMode::path ? &keyed : nullptr, label);
          EXPECT_GT(filmed.locations.size(), 10u);
        }
      }
    }
  }
}

// The camera's second difference over frames against that of one object flying the
// aim's path (linear keys: the aim is linear between the members' key times) with the
// radius the group's envelope least has, so that the follow and chase plans are the
// same: the group's camera is that one's moved along the direction by what the dolly
// adds to the distance, so its second difference is at most the one object's plus the
// dolly's, D(1) times the envelope's (whose smoothness ReachEnvelope's test bounds).
TEST(CameraTarget, TheCameraIsAsSmoothAsForOneObjectOnTheAimsPathPlusTheDolly) {
  int n = 0;
  for (const std::vector<MemberSpec>& specs : scenarios()) {
    ++n;
    const Group group(specs, 1);
    const CameraTarget& target = group.target();
    std::vector<double> times;
    for (const MemberSpec& spec : specs) {
      for (const Key& k : spec.keys) times.push_back(k.t);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    TargetSampler sampler(target);
    std::vector<Key> aim_keys;
    for (double t : times) aim_keys.push_back({t, expected_aim(target, sampler.positions(t))});
    const Track aim_track = track_from(key_text(aim_keys, 1));
    const Interpolator aim_curve(aim_track, {});
    for (CameraMode mode : {CameraMode::frame, CameraMode::chase}) {
      CameraSettings settings;
      settings.mode = mode;
      const ReachEnvelope envelope(target, settings.smooth_seconds, kFps);
      const CameraTarget one = CameraTarget::single(aim_curve, envelope.smallest());
      const Filmed of_group = film(target, settings), of_one = film(one, settings);
      // The distance of a unit sphere through the nominal lens at --framing 0.4.
      const double unit = std::sqrt(1 + 1 / std::pow(0.4 * std::tan(degrees_to_radians(20)), 2));
      const FrameTiming timing = *frame_timing(target.start_time(), target.end_time(), kFps, 1e6);
      double dolly_largest = 0;
      for (std::size_t i = 1; i + 1 < of_group.locations.size(); ++i) {
        const double dolly =
            unit * std::fabs(envelope.at(timing.time(i + 1)) - 2 * envelope.at(timing.time(i)) +
                             envelope.at(timing.time(i - 1)));
        dolly_largest = std::max(dolly_largest, dolly / of_group.radii[i]);
        if (mode == CameraMode::frame) {
          EXPECT_LE(second_difference(of_group.locations, i),
                    second_difference(of_one.locations, i) + dolly + 1e-9 * of_group.radii[i])
              << "scenario " << n << " frame " << i;
        }
      }
      // The chase camera's dolly is along a heading that turns: the turn and the dolly
      // multiply, so it is bounded by a few of each, measured.
      EXPECT_LE(of_group.largest_ratio, of_one.largest_ratio + 3 * dolly_largest + 1e-12)
          << "scenario " << n;
      std::printf(
          "scenario %d, %s: second difference / radius %.3g, one object %.3g, the "
          "dolly's %.3g; the members fill %.3f to %.3f of the framing; zoom bend %.3g\n",
          n, mode == CameraMode::frame ? "frame" : "chase", of_group.largest_ratio,
          of_one.largest_ratio, dolly_largest, of_group.least_share, of_group.largest_share,
          of_group.largest_zoom_bend);
      // Where the planned lens is tight the members fill the framing (within the
      // sampling's 0.2 %).
      EXPECT_GE(of_group.largest_share, 0.998) << "scenario " << n;
      // The zoom is planned, not the members' extent frame by frame: its second
      // difference (in log tan, a frame apart) stays under 0.009 in these scenarios,
      // where a lens that followed the extent itself bends 0.01 to 0.1.
      EXPECT_LE(of_group.largest_zoom_bend, 0.009) << "scenario " << n;
    }
  }
}

TEST(CameraTarget, AimIsTheWeightedMeanAndWeightZeroIsNotFramed) {
  const Group group({{"light", {{0, {0, 0, 0}}, {2, {4, 0, 0}}}, 1, 1},
                     {"heavy", {{0, {8, 0, 0}}, {2, {8, 4, 0}}}, 1, 3},
                     {"ghost", {{0, {0, 500, 0}}, {2, {-900, 0, 0}}}, 5, 0}},
                    1);
  const CameraTarget& target = group.target();
  ASSERT_EQ(target.framed().size(), 2u);
  TargetSampler sampler(target);
  const std::vector<Vec3>& p = sampler.positions(1);
  // (1 (2, 0, 0) + 3 (8, 2, 0)) / 4: three quarters of the way to the heavy one.
  EXPECT_TRUE(near_vec(target.aim(p), {6.5, 1.5, 0}, 1e-12));
  EXPECT_DOUBLE_EQ(target.reach(p, target.aim(p)), length(Vec3{-4.5, -1.5, 0}) + 1);
  // The ghost, far away, is not framed: the track camera frames the two alone.
  CameraSettings settings;
  settings.mode = CameraMode::track;
  const Filmed filmed = film(target, settings);
  const FrameTiming timing = *frame_timing(0, 2, kFps, 1000);
  EXPECT_LT(sample_path_bounds(target, timing).radius, 10);
  EXPECT_EQ(sample_path_bounds(target, timing).object_radius, 1);
  EXPECT_LT(filmed.radii.back(), 10);
  EXPECT_THROW(CameraTarget({{"ghost", &group.curve(2), 5, 0}}), std::invalid_argument);
  EXPECT_THROW(CameraTarget({{"a", &group.curve(0), 0, 1}}), std::invalid_argument);
}

// The envelope at a fine sampling: never short of R by more than R changes in a grid
// step, exactly R where R is constant, and smooth.
TEST(ReachEnvelope, HoldsTheReachSmoothlyAndIsExactForAConstantReach) {
  for (const std::vector<MemberSpec>& specs : scenarios()) {
    const Group group(specs, 1);
    const CameraTarget& target = group.target();
    const double sigma = 0.5;
    const ReachEnvelope envelope(target, sigma, kFps);
    TargetSampler sampler(target);
    const double fine = 1 / (8 * kFps);
    std::vector<double> reach, smooth;
    for (double t = target.start_time(); t <= target.end_time(); t += fine) {
      const std::vector<Vec3>& p = sampler.positions(t);
      reach.push_back(expected_reach(target, p, expected_aim(target, p)));
      smooth.push_back(envelope.at(t));
    }
    const double range = *std::max_element(reach.begin(), reach.end()) -
                         *std::min_element(reach.begin(), reach.end());
    // R's largest change over one grid step of the envelope: the most a peak of R between
    // two grid points can rise above the line between them.
    const std::size_t per_step = static_cast<std::size_t>(std::ceil(envelope.grid_step() / fine));
    double shortfall = 0, bend = 0, raw_bend = 0, step_change = 0;
    for (std::size_t i = 0; i < reach.size(); ++i) {
      shortfall = std::max(shortfall, reach[i] - smooth[i]);
      if (i >= per_step)
        step_change = std::max(step_change, std::fabs(reach[i] - reach[i - per_step]));
      if (i > 0 && i + 1 < reach.size()) {
        bend = std::max(bend, std::fabs(smooth[i + 1] - 2 * smooth[i] + smooth[i - 1]));
        raw_bend = std::max(raw_bend, std::fabs(reach[i + 1] - 2 * reach[i] + reach[i - 1]));
      }
    }
    // On the grid the envelope holds R and its neighbours; between, it is short by at
    // most what R changes over a step.
    EXPECT_LE(shortfall, step_change);
    // A second difference over 1/240 s: at most that of a curve bending over sigma.
    EXPECT_LE(bend, 2 * range * fine * envelope.grid_step() / (sigma * sigma));
    std::printf(
        "envelope: short of R by at most %.2g of its range; second difference %.3g "
        "(R's own %.3g)\n",
        shortfall / range, bend, raw_bend);
  }
  // A rigid formation, translating: R is constant, and so is the envelope, exactly.
  const Group rigid({{"a", {{0, {0, 0, 0}}, {1, {5, 0, 0}}, {3, {-2, 0, 0}}}, 0.5},
                     {"b", {{0, {0, 1, 2}}, {1, {5, 1, 2}}, {3, {-2, 1, 2}}}, 0.25, 2}},
                    1);
  TargetSampler sampler(rigid.target());
  const std::vector<Vec3>& p = sampler.positions(0);
  const double constant = rigid.target().reach(p, rigid.target().aim(p));
  const ReachEnvelope envelope(rigid.target(), 0.5, kFps);
  for (double t = -1; t <= 4; t += 0.01) {
    const std::vector<Vec3>& q = sampler.positions(t);
    ASSERT_EQ(rigid.target().reach(q, rigid.target().aim(q)), constant);
    ASSERT_EQ(envelope.at(t), constant) << t;
  }
}

// Two objects flying apart at constant speeds from the first key: R is straight in time,
// and the envelope is R itself, to the ends (continued by reflection, not held).
TEST(ReachEnvelope, IsTheReachWhereTheReachIsStraightInTime) {
  const Group apart({{"a", {{0, {1, 0, 0}}, {4, {9, 0, 0}}}, 0.5},
                     {"b", {{0, {-1, 0, 0}}, {4, {-7, 0, 0}}}, 0.5}},
                    1);
  const ReachEnvelope envelope(apart.target(), 0.5, kFps);
  TargetSampler sampler(apart.target());
  for (double t = 0; t <= 4; t += 0.01) {
    const std::vector<Vec3>& p = sampler.positions(t);
    const double reach = apart.target().reach(p, apart.target().aim(p));
    ASSERT_NEAR(envelope.at(t), reach, 1e-9 * reach) << t;
  }
}

// A clip of days with a smoothing of frames, and one of 1e-300 s: the grid stays within
// kMaxSmoothingGridPoints points, and the envelope holds R at the ends.
TEST(ReachEnvelope, GridIsBoundedForAnyClip) {
  for (double duration : {1e6, 1e-300}) {
    const Group group({{"a", {{0, {0, 0, 0}}, {duration, {1, 0, 0}}}, 0.5},
                       {"b", {{0, {0, 1, 0}}, {duration, {-1, 1, 0}}}, 0.5}},
                      1);
    const ReachEnvelope envelope(group.target(), 0.01, kFps);
    EXPECT_GE(envelope.grid_step() * static_cast<double>(kMaxSmoothingGridPoints),
              duration * (1 - 1e-12));
    TargetSampler sampler(group.target());
    for (double t : {0.0, duration}) {
      const std::vector<Vec3>& p = sampler.positions(t);
      EXPECT_GE(envelope.at(t), group.target().reach(p, group.target().aim(p)) * (1 - 1e-12));
    }
  }
}

TEST(CameraPlanner, NamesAGroupMemberTooSmallToRead) {
  // A large member stays; a small one flies far away: the group grows, and the small one
  // falls under 2 % of the height.
  const Group group({{"big", {{0, {0, 0, 0}}, {4, {0, 0, 0}}}, 5},
                     {"speck", {{0, {7, 0, 0}}, {2, {7, 0, 0}}, {4, {100, 0, 0}}}, 1}},
                    1);
  CameraSettings settings;
  const FrameTiming timing = *frame_timing(0, 4, kFps, 1000);
  CameraPlanner planner(group.target(), timing, settings,
                        sample_path_bounds(group.target(), timing), nullptr, kBlur);
  TargetSampler sampler(group.target());
  double first = NAN, last = NAN, smallest = 1;
  for (std::uint64_t i = 0; i < timing.count; ++i) {
    const double t = timing.time(i);
    const std::vector<Vec3>& p = sampler.positions(t);
    const CameraView view = planner.view(t, p);
    EXPECT_GE(height_share(view, settings.aspect(), p[0], 5), 0.02);
    const double share = height_share(view, settings.aspect(), p[1], 1);
    if (share < 0.02) {
      if (std::isnan(first)) first = t;
      last = t;
      smallest = std::min(smallest, share);
    }
  }
  ASSERT_FALSE(std::isnan(first));
  EXPECT_GT(first, 0.5);  // it starts large enough
  ASSERT_EQ(planner.small_members().size(), 1u);
  const SmallMember& small = planner.small_members()[0];
  EXPECT_EQ(small.name, "speck");
  EXPECT_EQ(small.first_time, first);
  EXPECT_EQ(small.last_time, last);
  EXPECT_NEAR(small.smallest_fraction, smallest, 1e-12);
  std::printf("speck: under 2 %% from %.3f s to %.3f s, at least %.4f\n", first, last, smallest);
}

TEST(CameraPlanner, AKeyedCameraInsideTheGroupsSphereStopsTheRunNamingIt) {
  const Group group({{"left", {{0, {-2, 0, 0}}, {2, {-2, 0, 0}}}, 0.5},
                     {"right", {{0, {2, 0, 0}}, {2, {2, 0, 0}}}, 0.5}},
                    1);
  Diagnostics diagnostics("cam.txt");
  // Between the two members at t = 1: outside both spheres, inside the group's.
  const auto path =
      build_camera_path(parse_camera_keys("0, 0,0,-9\n1, 0,0.1,0\n2, 0,0,9\n", diagnostics),
                        TranslationMode::linear, diagnostics);
  ASSERT_TRUE(path.has_value());
  CameraSettings settings;
  settings.mode = CameraMode::path;
  const FrameTiming timing = *frame_timing(0, 2, kFps, 1000);
  try {
    CameraPlanner(group.target(), timing, settings, sample_path_bounds(group.target(), timing),
                  &*path);
    FAIL() << "no error";
  } catch (const CameraError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("the camera comes too close to the group at t = "), std::string::npos)
        << message;
    EXPECT_NE(message.find("inside the group's sphere of radius 2.5"), std::string::npos)
        << message;
  }
}

TEST(CameraPath, AKeyInsideAGroupMemberNamesIt) {
  const Group group({{"glider", {{0, {0, 0, 0}}, {2, {4, 0, 0}}}, 1},
                     {"ball", {{0, {0, 5, 0}}, {2, {0, 5, 0}}}, 0.5, 0}},
                    1);
  Diagnostics diagnostics("cam.txt");
  const RawKeyframes raw = parse_camera_keys("0, 0,0,-5\n1, 0,5.25,0\n2, 4,0,-5\n", diagnostics);
  const auto path = build_camera_path(raw, TranslationMode::linear, diagnostics);
  ASSERT_TRUE(path.has_value());
  check_camera_keys_clear(raw, *path, group.target(), diagnostics);
  ASSERT_EQ(diagnostics.error_count(), 1u);
  EXPECT_EQ(diagnostics.format(diagnostics.items().front()),
            "cam.txt:2:4: error: the camera key at t = 1 s is 0.25 from the object ball's origin, "
            "inside its bounding sphere of radius 0.5: the camera would be inside the object");
}

}  // namespace
}  // namespace keyframe
