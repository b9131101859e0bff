// Translation between core types and ralign.v1 messages, client side:
// requests out, results in.
#pragma once

#include <google/protobuf/repeated_field.h>

#include <vector>

#include "ralign/curve_spec.hpp"
#include "ralign/options.hpp"
#include "ralign/report.hpp"
#include "ralign/v1/ralign.pb.h"

namespace ralign::client {

void to_proto(const std::vector<CurveSpec>& curves, v1::CurveSet* out);
void to_proto(const AlignOptions& options, v1::Options* out);
AlignStatus to_status(v1::StepResult::Status status);
AlignReport to_report(const v1::StepReport& report, v1::StepResult::Status status,
                      const std::string& message);

template <class T>
std::vector<T> to_vector(const google::protobuf::RepeatedField<T>& field) {
  return std::vector<T>(field.begin(), field.end());
}

}  // namespace ralign::client
