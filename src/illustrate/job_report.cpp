#include "illustrate/job_report.h"

namespace synopsis {

nlohmann::json render_report(const RenderJobResult& r, double seconds) {
  const StrobeReport& rep = r.report;
  nlohmann::json j;
  j["width"] = rep.width;
  j["height"] = rep.height;
  j["poses"] = nlohmann::json::array();
  for (const PoseReport& p : rep.poses) {
    nlohmann::json pose = {
        {"rank", p.rank}, {"frame", p.frame}, {"time", p.time}, {"opacity", p.opacity}, {"coverage", p.coverage}};
    pose["bbox"] = p.bbox ? nlohmann::json(*p.bbox) : nlohmann::json(nullptr);
    pose["ellipse"] = nullptr;
    if (p.ellipse)
      pose["ellipse"] = {{"centre", {p.ellipse->centre.x(), p.ellipse->centre.y()}},
                         {"axes", {p.ellipse->axes.x(), p.ellipse->axes.y()}},
                         {"angle", p.ellipse->angle}};
    if (r.panels.size() > 1) pose["panel"] = p.panel;
    j["poses"].push_back(pose);
  }
  if (r.panels.size() > 1) {
    j["panels"] = nlohmann::json::array();
    for (const PanelResult& panel : r.panels)
      j["panels"].push_back({panel.rect.x, panel.rect.y, panel.rect.width, panel.rect.height});
  }
  if (!r.segments.empty()) {
    j["segments"] = nlohmann::json::array();
    for (const ClipSegment& seg : r.segments) j["segments"].push_back({{"first", seg.first}, {"last", seg.last}});
  }
  j["overlap"]["total"] = rep.total_overlap;
  j["overlap"]["pairs"] = nlohmann::json::array();
  for (const RankOverlap& o : rep.pairs) j["overlap"]["pairs"].push_back({o.rank_a, o.rank_b, o.fraction});
  // Beyond the contract: how the strobe chose, what was rendered and what it cost.
  if (!r.decisions.empty()) {
    j["candidates"] = nlohmann::json::array();
    for (const PoseDecision& d : r.decisions) {
      const KeyPose& p = r.key_poses.poses[static_cast<size_t>(d.candidate)];
      j["candidates"].push_back({{"rank", p.rank},
                                 {"frame", p.frame},
                                 {"state", pose_state_name(d.state)},
                                 {"overlap", d.overlap},
                                 {"hides", d.hides}});
    }
  }
  if (r.layout)
    j["layout"] = {{"energy_before", r.layout->energy_before},
                   {"energy_after", r.layout->energy_after},
                   {"overlap_before", r.layout->overlap_before},
                   {"overlap_after", r.layout->overlap_after}};
  if (r.choice)
    j["layout_choice"] = {{"chosen", r.choice->laid_out ? "expanded" : "strobe"},
                          {"poses", r.choice->asked},
                          {"left_out", r.choice->left_out},
                          {"ghosts", r.choice->ghosts},
                          {"overlap", r.choice->overlap},
                          {"why", r.choice->why()}};
  if (r.views) {
    j["views"] = nlohmann::json::array();
    for (const ViewTrial& v : r.views->trials)
      j["views"].push_back({{"azimuth", v.azimuth},
                            {"elevation", v.elevation},
                            {"projection", v.orthographic ? "orthographic" : "perspective"},
                            {"overlap", v.overlap},
                            {"in_order", v.in_order}});
    j["view"] = r.views->chosen;
  }
  j["clip"] = r.clip.path;
  j["style"] = style_name(r.plan.style);
  j["method"] = r.scene.selection.method;
  j["spp"] = r.plan.spp;
  const RenderStats& st = r.stats;
  j["render"] = {{"rays", st.rays()},
                 {"seconds", st.total_seconds},
                 {"rays_per_second", st.total_seconds > 0 ? static_cast<double>(st.rays()) / st.total_seconds : 0.0}};
  j["seconds"] = seconds;
  return j;
}

}  // namespace synopsis
