#include "shared/telemetry/descriptor_set.h"

#include <google/protobuf/descriptor.pb.h>

#include <set>
#include <string>

namespace handpick::telemetry {
namespace {

// Adds `file` after its dependencies (post-order), so readers can build the pool in order.
void AddFileWithDependencies(const google::protobuf::FileDescriptor* file,
                             std::set<std::string>& added,
                             google::protobuf::FileDescriptorSet& set) {
  if (!added.insert(file->name()).second) return;
  for (int i = 0; i < file->dependency_count(); ++i) {
    AddFileWithDependencies(file->dependency(i), added, set);
  }
  file->CopyTo(set.add_file());
}

}  // namespace

std::string FileDescriptorSetBytes(const google::protobuf::Descriptor* message) {
  google::protobuf::FileDescriptorSet set;
  std::set<std::string> added;
  AddFileWithDependencies(message->file(), added, set);
  return set.SerializeAsString();
}

}  // namespace handpick::telemetry
