// Rig-map JSON (scenes/rigs/*.json) -> JointMap, then bound with MakeHuman's reference points to the
// CMU walk's skeleton on a small box mesh (the map's checks against the skeleton and the points,
// the fit, the scale, bone heat and the weights all run; the box keeps each run fast).
#include "fuzz_input.h"
#include "motion/bvh.h"
#include "rig/obj_mesh.h"
#include "rig/obj_rig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopsis;
  static const Skeleton skeleton =
      parse_bvh(fuzz::repository_file("tests/data/mocap/cmu_02_01_walk.bvh"), "walk.bvh").skeleton;
  static const ReferencePoints points =
      parse_reference_points("points.txt", fuzz::repository_file("scenes/meshes/makehuman_hm08_joint_centroids.txt"));
  static const TriangleMesh box =
      parse_obj_mesh("box.obj",
                     "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv -1 17 -1\nv 1 17 -1\nv 1 17 1\nv -1 17 1\n"
                     "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n");
  fuzz::accept(
      [&] { bind_mesh(box, skeleton, parse_joint_map("scenes/rigs/fuzz.json", fuzz::text_of(data, size)), points); });
  return 0;
}
