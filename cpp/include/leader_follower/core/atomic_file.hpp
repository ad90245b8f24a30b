#pragma once

#include <string>

namespace leader_follower {

// Writes contents to path through a temporary file in the same folder and a rename,
// so readers see the old file or the new one, never a partial one. Throws on failure.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace leader_follower
