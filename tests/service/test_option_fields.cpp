// Every representation of AlignOptions carries every field: the protocol's
// Options message names them as the core does (option_fields), and the C++
// client's message carries each one (tests/server/test_option_fields.cpp
// takes the server's conversion back, tests/python the Python client's).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "convert.hpp"
#include "ralign/options.hpp"
#include "ralign/v1/ralign.pb.h"

namespace ralign {
namespace {

TEST(OptionFields, TheProtocolNamesEveryOptionAsTheCoreDoes) {
  const google::protobuf::Descriptor* d = v1::Options::descriptor();
  std::set<std::string> proto;
  for (int i = 0; i < d->field_count(); ++i) proto.insert(d->field(i)->name());
  EXPECT_EQ(proto, std::set<std::string>(option_fields().begin(), option_fields().end()));
}

// Whether a field of the message holds other than its type's zero (which
// the server reads as "its default").
bool set_in(const v1::Options& m, const google::protobuf::FieldDescriptor* f) {
  const google::protobuf::Reflection* r = m.GetReflection();
  using T = google::protobuf::FieldDescriptor;
  switch (f->cpp_type()) {
    case T::CPPTYPE_INT32:
      return r->GetInt32(m, f) != 0;
    case T::CPPTYPE_DOUBLE:
      return r->GetDouble(m, f) != 0;
    case T::CPPTYPE_BOOL:
      return r->GetBool(m, f);
    case T::CPPTYPE_ENUM:
      return r->GetEnumValue(m, f) != 0;
    default:
      return false;
  }
}

TEST(OptionFields, TheClientsMessageCarriesEveryField) {
  AlignOptions o;
  o.slide_boundary = true;
  o.relax_reference = true;
  o.min_quality = 0.15;  // the other fields' defaults are not zero
  v1::Options message;
  client::to_proto(o, &message);
  const google::protobuf::Descriptor* d = v1::Options::descriptor();
  for (int i = 0; i < d->field_count(); ++i)
    EXPECT_TRUE(set_in(message, d->field(i))) << d->field(i)->name() << " is not sent";
}

}  // namespace
}  // namespace ralign
