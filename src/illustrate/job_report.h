// job_report.h — a render job's report as JSON (`synopsis render --report FILE`).
//
// The contract: width and height; per shown pose its rank, frame, time, opacity, coverage, bbox
// [x0, y0, x1, y1) in page pixels (null when not in the picture), ellipse (centre, axes, angle;
// null without a silhouette) and, on a page of panels, its panel; panels [x, y, w, h] and
// segments {first, last} where the style has them; overlap (total and [rank_a, rank_b,
// fraction] pairs). Beyond the contract: the strobe's candidates and their decisions, the
// expanded layout's energies, auto's and the thumbnail's layout_choice (chosen "strobe" or
// "expanded", poses, left_out, ghosts, overlap and the sentence `why`), the views tried
// (azimuth, elevation, projection, overlap, in_order) and the index of the one kept, the clip,
// style, method, spp, the renders' rays and time, and the job's wall time `seconds`
// (measurements: the one part that differs from run to run).
#pragma once

#include <nlohmann/json.hpp>

#include "illustrate/render_job.h"

namespace synopsis {

nlohmann::json render_report(const RenderJobResult& r, double seconds);

}  // namespace synopsis
