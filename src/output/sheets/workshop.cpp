// The `sheets` command's work (workshop.h): read, cut, lay out, nest, write, rename.
#include "output/sheets/workshop.h"

#include "output/atomic_file.h"
#include "output/sheets/alignment_marks.h"
#include "output/sheets/cut_mesh_ply.h"
#include "output/sheets/cut_sheets.h"
#include "output/sheets/cutlist.h"
#include "output/sheets/dxf_writer.h"
#include "output/sheets/nesting_output.h"
#include "output/sheets/sheet_svg.h"
#include "output/sheets/strip_obj.h"

#include "kernel/input_number.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>

namespace straightstrip {
namespace {

namespace fs = std::filesystem;

// Default mark spacing: five material widths, a mark about every hand's breadth on a lath.
constexpr double kDefaultMarksPerWidth = 5;

double positive_number(const std::string& text, const std::string& what) {
  const auto v = parse_decimal(text);
  if (!v || !(v->nearest > 0)) throw InputError(what + ": '" + text + "' is not a positive decimal number");
  return v->nearest;
}

void write_marks_csv(const std::string& path, const std::vector<PiecePart>& parts, double scale,
                     const std::string& unit) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "mark,part,edge,x_" << unit << ",y_" << unit << ",partner_part\n";
    for (const PiecePart& p : parts)
      for (const AlignmentMark& m : p.marks)
        out << m.name << "," << p.label << "," << (m.on_inner_edge ? "inner" : "trim") << ","
            << csv_number(m.x * scale) << "," << csv_number(m.y * scale) << "," << parts[m.partner_part].label << "\n";
  });
}

// A temporary sibling of `dir` (same file system, so the final rename is atomic).
std::string temporary_folder(const std::string& dir) {
  fs::path target = fs::absolute(dir);
  std::string leaf = ".";  // hidden, so that a listing of the parent does not show it
  leaf += target.filename().string();
  leaf += ".tmp-XXXXXX";
  std::string name = (target.parent_path() / leaf).string();
  if (!fs::is_directory(target.parent_path()))
    throw FileWriteError(dir, "its parent folder " + target.parent_path().string() + " does not exist");
  if (!mkdtemp(name.data())) throw FileWriteError(dir, "cannot make a temporary folder beside it");
  return name;
}

// `dir` replaced by `made`: an earlier output of this command (it holds a cutlist.csv) or an
// empty folder may be replaced; anything else is refused.
void move_into_place(const std::string& made, const std::string& dir) {
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir) || (!fs::is_empty(dir) && !fs::exists(fs::path(dir) / "cutlist.csv")))
      throw InputError("-o " + dir + ": exists and is not an earlier output of `sheets` (no cutlist.csv): not replaced");
    fs::remove_all(dir);
  }
  std::error_code ec;
  fs::rename(made, dir, ec);
  if (ec) throw FileWriteError(dir, ec.message());
}

void check_options(const WorkshopOptions& o) {
  millimetres_per(o.unit);
  if (!(o.scale > 0) || !std::isfinite(o.scale)) throw InputError("--scale must be a positive number");
  if (!(o.mark_every >= 0)) throw InputError("--mark-every must be positive");
  if (!(o.kerf >= 0)) throw InputError("--kerf must not be negative");
}

// The stock plan, or why there is none.
Nesting nest(const std::vector<StockPiece>& pieces, const WorkshopOptions& o) {
  const auto longest = std::max_element(pieces.begin(), pieces.end(),
                                        [](const StockPiece& a, const StockPiece& b) { return a.length < b.length; });
  if (longest != pieces.end() && longest->length > *o.stock)
    throw InputError("--stock " + csv_number(*o.stock) + " " + o.unit + " is shorter than piece " + longest->label +
                     " (" + csv_number(longest->length) + " " + o.unit + "): no plank holds it");
  std::vector<double> lengths;
  for (const StockPiece& p : pieces) lengths.push_back(p.length);
  Nesting n = nest_stock(lengths, *o.stock, o.kerf);
  if (o.stock_count > 0 && static_cast<long>(n.planks.size()) > o.stock_count)
    throw NestingError("the pieces need " + std::to_string(n.planks.size()) + " planks of " + csv_number(*o.stock) +
                       " " + o.unit + (n.optimal ? " (the fewest possible)" : "") + ", only " +
                       std::to_string(o.stock_count) + " are available");
  return n;
}

}  // namespace

std::array<double, 2> parse_sheet_size(const std::string& text) {
  size_t at = text.find("×"), skip = std::string("×").size();
  if (at == std::string::npos) at = text.find_first_of("xX"), skip = 1;
  if (at == std::string::npos) throw InputError("--sheet '" + text + "': expected W×H (or WxH), e.g. 2440x1220");
  return {positive_number(text.substr(0, at), "--sheet width"), positive_number(text.substr(at + skip), "--sheet height")};
}

std::pair<double, long> parse_stock(const std::string& text) {
  const size_t comma = text.find(',');
  const double length = positive_number(text.substr(0, comma), "--stock length");
  if (comma == std::string::npos) return {length, 0};
  const std::string count = text.substr(comma + 1);
  if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || std::stol(count) <= 0)
    throw InputError("--stock '" + text + "': the count after the comma must be a positive integer");
  return {length, std::stol(count)};
}

WorkshopSummary write_workshop(const std::string& dir, const RawMesh& raw, const Topology& topology,
                               const nlohmann::json& json, const WorkshopOptions& o) {
  check_options(o);
  const WorkshopTiling tiling = read_workshop_tiling(raw, topology, json);
  std::vector<PiecePart> parts = cut_pieces(tiling);
  WorkshopSummary sum;
  const double every = o.mark_every > 0 ? o.mark_every / o.scale : kDefaultMarksPerWidth * tiling.width;
  sum.mark_pairs = place_alignment_marks(tiling, parts, every);
  std::optional<std::array<double, 2>> sheet;
  if (o.sheet) sheet = std::array<double, 2>{(*o.sheet)[0] / o.scale, (*o.sheet)[1] / o.scale};
  const std::vector<Sheet> sheets = lay_out_sheets(parts, tiling.width, sheet, o.scale, o.unit);
  std::vector<StockPiece> stock_pieces;
  for (const PiecePart& p : parts) stock_pieces.push_back({p.label, p.material_length() * o.scale});
  if (o.stock) {
    sum.nesting = nest(stock_pieces, o);
    sum.nested = true;
    sum.nesting_waste = nesting_waste(stock_pieces, sum.nesting, *o.stock);
  }
  const StripFaces faces = cut_mesh_along_curves(tiling);

  const std::string tmp = temporary_folder(dir);
  try {
    auto file = [&](const std::string& name) {
      sum.files.push_back(name);
      return (fs::path(tmp) / name).string();
    };
    for (const Sheet& s : sheets) {
      const Drawing d = draw_sheet(s, parts, tiling, o.scale, o.unit);
      write_sheet_svg(file(s.name + ".svg"), d, o.unit);
      write_sheet_dxf(file(s.name + ".dxf"), d, o.unit);
    }
    write_cut_list_csv(file("cutlist.csv"), tiling, parts, o.scale, o.unit);
    write_marks_csv(file("marks.csv"), parts, o.scale, o.unit);
    if (o.stock) {
      write_nesting_csv(file("nesting.csv"), stock_pieces, sum.nesting, *o.stock, o.kerf, o.stock_count, o.unit);
      write_nesting_svg(file("nesting.svg"), stock_pieces, sum.nesting, *o.stock, o.kerf, o.unit);
    }
    write_strip_obj(file("strips.obj"), file("strips.mtl"), tiling);
    write_cut_mesh_ply(file("cut_mesh.ply"), tiling, faces);
    move_into_place(tmp, dir);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
  const CutListTotals totals = cut_list_totals(tiling, parts);
  sum.strips = static_cast<long>(tiling.strips.size());
  sum.parts = static_cast<long>(parts.size());
  sum.sheets = static_cast<long>(sheets.size());
  sum.total_material_length = totals.material_length * o.scale;
  sum.total_area = totals.area * o.scale * o.scale;
  sum.waste = totals.waste;
  sum.face_pieces = static_cast<long>(faces.pieces.size());
  sum.unlabelled_pieces = faces.unlabelled_pieces;
  sum.runs_not_split = faces.runs_not_split;
  return sum;
}

}  // namespace straightstrip
