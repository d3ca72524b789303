// The cut list of cutlist.h (docs/algorithm.md §6: a panel laid along its inner curve).
#include "output/sheets/cutlist.h"

#include "output/atomic_file.h"

#include <cstdio>
#include <ostream>

namespace straightstrip {
namespace {

std::string labels(const WorkshopTiling& tiling, const std::vector<int>& strips) {
  std::string out;
  for (int s : strips) out += (out.empty() ? "" : ";") + tiling.strips[s].label;
  return out;
}

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

CutListTotals cut_list_totals(const WorkshopTiling& tiling, const std::vector<PiecePart>& parts) {
  CutListTotals t;
  for (const PiecePart& p : parts) t.material_length += p.material_length();
  for (const WorkshopStrip& s : tiling.strips) t.area += s.area;
  t.waste = t.material_length > 0 ? 1 - t.area / (tiling.width * t.material_length) : 0;
  return t;
}

void write_cut_list_csv(const std::string& path, const WorkshopTiling& tiling, const std::vector<PiecePart>& parts,
                        double scale, const std::string& unit) {
  const std::string u = "_" + unit, u2 = "_" + unit + "2";
  write_file_atomically(path, [&](std::ostream& out) {
    out << "label,side,order,inner_curve,parent_curve,parts,inner_length" << u << ",material_length" << u
        << ",max_width" << u << ",area" << u2 << ",usage,start_x" << u << ",start_y" << u << ",start_z" << u
        << ",end_x" << u << ",end_y" << u << ",end_z" << u << ",inner_neighbours,outer_neighbours\n";
    for (size_t i = 0; i < tiling.strips.size(); ++i) {
      const WorkshopStrip& s = tiling.strips[i];
      const WorkshopCurve& inner = tiling.curves[s.inner];
      double material = 0;
      int count = 0;
      for (const PiecePart& p : parts)
        if (p.strip == static_cast<int>(i)) material += p.material_length(), ++count;
      const Xyz a = inner.points.front().front(), b = inner.points.back().back();
      out << s.label << "," << s.side << "," << s.order << "," << inner.id << ","
          << (inner.parent_id < 0 ? std::string() : std::to_string(inner.parent_id)) << "," << count << ","
          << csv_number(s.inner_length * scale) << "," << csv_number(material * scale) << ","
          << (s.has_max_width ? csv_number(s.max_width * scale) : std::string()) << ","
          << csv_number(s.area * scale * scale) << "," << csv_number(s.usage);
      for (const Xyz& p : {a, b})
        for (double c : p) out << "," << csv_number(c * scale);
      out << "," << csv_field(labels(tiling, s.inner_neighbours)) << ","
          << csv_field(s.outer < 0 ? std::string("boundary") : labels(tiling, s.outer_neighbours)) << "\n";
    }
    const CutListTotals t = cut_list_totals(tiling, parts);
    out << "\nsummary,value\n"
        << "total_material_length" << u << "," << csv_number(t.material_length * scale) << "\n"
        << "total_area" << u2 << "," << csv_number(t.area * scale * scale) << "\n"
        << "mesh_area" << u2 << "," << csv_number(tiling.mesh_area * scale * scale) << "\n"
        << "waste_percent," << csv_number(100 * t.waste) << "\n"
        << "width" << u << "," << csv_number(tiling.width * scale) << "\n"
        << "strips," << tiling.strips.size() << "\n"
        << "parts," << parts.size() << "\n";
  });
}

}  // namespace straightstrip
