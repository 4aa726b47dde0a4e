// Regenerates threejs_cmu_02_01_walk.json: world joint positions of a few frames of a BVH file as
// three.js's BVHLoader computes them, an independent reference for synopsis's BVH reader and FK.
//
//   npm install --prefix /tmp/threejs three@0.187.0
//   node tests/data/reference/threejs_bvh_positions.mjs /tmp/threejs/node_modules/three \
//       tests/data/mocap/cmu_02_01_walk.bvh 1,100,343 tests/data/reference/threejs_cmu_02_01_walk.json
//
// The poses are applied straight from the clip's keyframes (keyframe i = file frame i), without the
// animation mixer, so no interpolation is involved. three.js keeps keyframes as 32-bit floats.
import { readFileSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [threeDir, bvhPath, frameList, outPath] = process.argv.slice(2);
if (!outPath) {
  console.error('usage: node threejs_bvh_positions.mjs THREE_DIR FILE.bvh F1,F2,... OUT.json');
  process.exit(2);
}
const three = await import(pathToFileURL(join(threeDir, 'build/three.module.js')).href);
const { BVHLoader } = await import(pathToFileURL(join(threeDir, 'examples/jsm/loaders/BVHLoader.js')).href);
const version = JSON.parse(readFileSync(join(threeDir, 'package.json'), 'utf8')).version;

const { skeleton, clip } = new BVHLoader().parse(readFileSync(bvhPath, 'utf8'));
const bones = skeleton.bones;  // joints and end sites, in file order
const byName = new Map(bones.filter((b) => b.name !== 'ENDSITE').map((b) => [b.name, b]));
const round = (v) => [v.x, v.y, v.z].map((c) => Number(c.toFixed(6)));

const frames = {};
for (const frame of frameList.split(',').map(Number)) {
  for (const track of clip.tracks) {
    const [name, property] = track.name.split('.');
    const bone = byName.get(name);
    if (property === 'position') bone.position.fromArray(track.values, frame * 3);
    else bone.quaternion.fromArray(track.values, frame * 4);
  }
  bones[0].updateMatrixWorld(true);
  const world = (b) => round(b.getWorldPosition(new three.Vector3()));
  frames[frame] = {
    joints: bones.filter((b) => b.name !== 'ENDSITE').map(world),
    end_sites: bones.filter((b) => b.name === 'ENDSITE').map(world),
  };
}

const out = {
  generator: `three.js ${version} BVHLoader via tests/data/reference/threejs_bvh_positions.mjs`,
  source: basename(bvhPath),
  joint_names: [...byName.keys()],
  frames,
};
writeFileSync(outPath, JSON.stringify(out) + '\n');
