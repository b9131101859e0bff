#include "ralign/report.hpp"

namespace ralign {

const char* to_string(AlignStatus s) {
  switch (s) {
    case AlignStatus::Aligned:
      return "aligned";
    case AlignStatus::Incomplete:
      return "incomplete";
    case AlignStatus::Rejected:
      return "rejected";
  }
  return "unknown";
}

}  // namespace ralign
