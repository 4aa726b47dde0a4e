#include "io/obj_export.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "io/atomic_file.h"
#include "util/error.h"

namespace synopsis {

namespace {

std::string clean_name(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '#') c = '_';
  return out;
}

void put(std::ostream& out, float value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  out.write(buffer, end - buffer);
}

void put(std::ostream& out, const char* prefix, const Eigen::Vector3f& v) {
  out << prefix;
  for (int k = 0; k < 3; ++k) {
    out << ' ';
    put(out, v[k]);
  }
  out << '\n';
}

bool unit_interval(float x) { return std::isfinite(x) && x >= 0 && x <= 1; }

}  // namespace

void write_obj(const std::filesystem::path& path, const std::vector<ObjGroup>& groups, const ObjUnits& units) {
  SYNOPSIS_CHECK(!groups.empty());
  SYNOPSIS_CHECK(std::isfinite(units.scale) && units.scale > 0);
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const ObjGroup& g : groups) {
    SYNOPSIS_CHECK(g.mesh != nullptr);
    SYNOPSIS_CHECK(g.mesh->normals.size() == g.mesh->positions.size());
    for (const Eigen::Vector3i& t : g.mesh->triangles)
      SYNOPSIS_CHECK(t.minCoeff() >= 0 && t.maxCoeff() < g.mesh->vertex_count());
    SYNOPSIS_CHECK(unit_interval(g.base_colour.x()) && unit_interval(g.base_colour.y()) &&
                   unit_interval(g.base_colour.z()));
    SYNOPSIS_CHECK(unit_interval(g.opacity) && unit_interval(g.roughness));
    names.push_back(clean_name(g.name));
    SYNOPSIS_CHECK(!names.back().empty() && seen.insert(names.back()).second);
  }
  std::filesystem::path library = path;
  library.replace_extension(".mtl");

  write_file_atomically(library, [&](std::ostream& out) {
    out << "# synopsis " << SYNOPSIS_VERSION << "\n";
    if (!units.note.empty()) out << "# " << units.note << "\n";
    for (size_t i = 0; i < groups.size(); ++i) {
      const ObjGroup& g = groups[i];
      const float shine = 1000.0f * (1.0f - g.roughness) * (1.0f - g.roughness);
      out << "\nnewmtl " << names[i] << "\n";
      out << "Ka 0 0 0\n";
      put(out, "Kd", g.base_colour);
      out << "Ks 0.04 0.04 0.04\nNs ";
      put(out, shine);
      out << "\nd ";
      put(out, g.opacity);
      out << "\nillum 2\n";
    }
  });

  write_file_atomically(path, [&](std::ostream& out) {
    out << "# synopsis " << SYNOPSIS_VERSION << "\n";
    if (!units.note.empty()) out << "# " << units.note << "\n";
    out << "mtllib " << library.filename().string() << "\n";
    const float scale = static_cast<float>(units.scale);
    long base = 1;  // OBJ indices are 1-based and count over the whole file
    for (size_t i = 0; i < groups.size(); ++i) {
      const TriangleMesh& m = *groups[i].mesh;
      out << "\no " << names[i] << "\ng " << names[i] << "\nusemtl " << names[i] << "\n";
      for (const Eigen::Vector3f& p : m.positions) put(out, "v", Eigen::Vector3f(scale * p));  // x 1 is exact
      for (const Eigen::Vector3f& n : m.normals) put(out, "vn", n);
      for (const Eigen::Vector3i& t : m.triangles) {
        out << 'f';
        for (int k = 0; k < 3; ++k) {
          const long index = base + t[k];
          out << ' ' << index << "//" << index;
        }
        out << '\n';
      }
      base += m.vertex_count();
    }
  });
}

}  // namespace synopsis
