// What an output format leaves out of a file's extras, said to the user:
// a solver's file must not lose its groups without a word.
#include <set>

#include "element_types.hpp"
#include "ralign/io/mesh_io.hpp"
#include "text_scanner.hpp"

namespace ralign::io {

namespace {

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::Gmsh:
      return "MSH";
    case MeshFormat::Vtk:
      return "legacy VTK";
    case MeshFormat::Vtu:
      return "VTU";
    case MeshFormat::Obj:
      return "OBJ";
    case MeshFormat::Off:
      return "OFF";
  }
  return "?";
}

std::string from(const MeshExtras& e) { return e.source.empty() ? "the input" : e.source; }

bool has_physical_groups(const GmshExtras& g) {
  if (!g.physical_names.empty()) return true;
  for (const GmshEntity& e : g.entities)
    if (!e.physical_tags.empty()) return true;
  for (int p : g.element_physicals)
    if (p != 0) return true;
  return false;
}

// MSH 2.2 gives each element its own physical tag; 4.1 gives them to
// entities. An entity whose elements disagree cannot keep them apart in 4.1.
void note_merged_groups(const MeshExtras& e, std::vector<std::string>& notes) {
  const GmshExtras& g = e.gmsh;
  if (g.version != MshVersion::V41 || g.element_physicals.empty()) return;
  for (const GmshEntity& entity : g.entities) {
    if (entity.physical_tags.size() > 1) {
      notes.push_back(from(e) + ": elementary entity " + std::to_string(entity.tag) +
                      " (dimension " + std::to_string(entity.dim) +
                      ") has elements in several physical groups; MSH 4.1 puts all of its "
                      "elements in each (write MSH 2.2 to keep them apart)");
    }
    if (entity.dim < 0)
      notes.push_back(from(e) + ": elements of a Gmsh type of unknown dimension (entity " +
                      std::to_string(entity.tag) + ") are not written to MSH 4.1");
  }
}

void note_gmsh(const MeshExtras& e, MeshFormat format, std::vector<std::string>& notes) {
  const GmshExtras& g = e.gmsh;
  if (format == MeshFormat::Gmsh) {
    note_merged_groups(e, notes);
    if (g.sections_version != g.version && (!g.head_sections.empty() || !g.tail_sections.empty()))
      notes.push_back(from(e) +
                      ": its sections ralign does not read ($NodeData, ...) are not "
                      "written in another MSH version");
    return;
  }
  if (has_physical_groups(g))
    notes.push_back(from(e) + ": its physical groups and names are not written to " +
                    format_name(format) + " (only MSH keeps them)");
  if (e.element_types == ElementTypes::Gmsh && !e.other_elements.empty())
    notes.push_back(from(e) + ": its " +
                    detail::count_of(static_cast<long long>(e.other_elements.size()), "element") +
                    " outside the mesh (boundary lines, points, ...) are not written to " +
                    format_name(format) + " (only MSH keeps them)");
}

void note_vtk(const MeshExtras& e, MeshFormat format, const MeshFields& fields,
              std::vector<std::string>& notes) {
  const bool vtk = format == MeshFormat::Vtk || format == MeshFormat::Vtu;
  if (!vtk) {
    if (!e.point_data.empty() || !e.cell_data.empty())
      notes.push_back(from(e) + ": its point and cell data are not written to " +
                      format_name(format) + " (only VTU and VTK keep them)");
    if (e.element_types == ElementTypes::Vtk && !e.other_elements.empty())
      notes.push_back(from(e) + ": its " +
                      detail::count_of(static_cast<long long>(e.other_elements.size()), "cell") +
                      " outside the mesh are not written to " + format_name(format));
    return;
  }
  auto replaced = [&](const std::vector<DataArray>& carried,
                      const std::vector<std::pair<std::string, std::vector<double>>>& own,
                      const char* kind) {
    std::set<std::string> names;
    for (const auto& f : own) names.insert(f.first);
    for (const DataArray& d : carried)
      if (names.count(d.name))
        notes.push_back(from(e) + ": its " + kind + " data '" + d.name +
                        "' is replaced by ralign's field of that name");
  };
  replaced(e.point_data, fields.point_data, "point");
  replaced(e.cell_data, fields.cell_data, "cell");
}

}  // namespace

std::vector<std::string> unwritten_extras(const MeshExtras& extras, MeshFormat format,
                                          const MeshFields& fields) {
  std::vector<std::string> notes;
  note_gmsh(extras, format, notes);
  note_vtk(extras, format, fields, notes);
  return notes;
}

}  // namespace ralign::io
