// OBJ text through tinyobjloader -> TriangleMesh, then bound to the CMU walk's skeleton with the
// MakeHuman joint map (the binding that follows every character mesh: fit, scale, bone heat,
// proportions, weights).
#include "fuzz_input.h"
#include "motion/bvh.h"
#include "rig/obj_mesh.h"
#include "rig/obj_rig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  static const Skeleton skeleton =
      parse_bvh(fuzz::repository_file("tests/data/mocap/cmu_02_01_walk.bvh"), "walk.bvh").skeleton;
  static const JointMap map = read_joint_map(fuzz::repository_path("scenes/rigs/makehuman_cmu.json"));
  static const ReferencePoints points = read_reference_points(map.points);
  fuzz::accept([&] { bind_mesh(parse_obj_mesh("fuzz.obj", fuzz::text_of(data, size)), skeleton, map, points); });
  return 0;
}
