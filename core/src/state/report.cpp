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

const char* to_string(GlobalEnd e) {
  switch (e) {
    case GlobalEnd::NotRun:
      return "not_run";
    case GlobalEnd::Converged:
      return "converged";
    case GlobalEnd::NoDescent:
      return "no_descent";
    case GlobalEnd::StepLimit:
      return "step_limit";
    case GlobalEnd::Tangled:
      return "tangled";
  }
  return "unknown";
}

}  // namespace ralign
