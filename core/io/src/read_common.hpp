// What the triangle and the tetrahedral readers share: the file's text,
// the dispatch by format, where a structural issue stands in the file, and
// the record of the elements orientation changed.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "formats.hpp"
#include "ralign/mesh.hpp"

namespace ralign::io::detail {

// MeshError "cannot open PATH: why".
std::string read_text(const std::string& path);
RawMesh read_raw(MeshFormat format, std::string_view text, const std::string& source,
                 Warnings& warnings);

// The triangle mesh of what a reader found (parse_mesh after reading).
ReadResult finish_triangles(RawMesh raw, Warnings warnings, const std::string& source);

// "source:line: message" when the issue names an element whose line is
// known, else "source: message".
std::string issue_message(const std::string& source, const MeshIssue& issue,
                          const std::vector<int>& lines);

// Appends to extras.reoriented each element whose nodes orientation changed.
template <std::size_t N>
void record_reoriented(const std::vector<std::array<int, N>>& given,
                       const std::vector<std::array<int, N>>& oriented, MeshExtras& extras) {
  for (std::size_t e = 0; e < given.size(); ++e) {
    if (given[e] == oriented[e]) continue;
    MeshExtras::Reoriented r;
    r.element = static_cast<int>(e);
    std::copy(given[e].begin(), given[e].end(), r.nodes.begin());
    extras.reoriented.push_back(r);
  }
}

// std::invalid_argument for a field without a name or of the wrong size.
void check_field_sizes(const std::vector<std::pair<std::string, std::vector<double>>>& fields,
                       std::size_t expected, const char* kind, const char* of);

}  // namespace ralign::io::detail
