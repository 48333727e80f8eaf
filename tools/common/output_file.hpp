#pragma once
// The contract's "data to files or stdout (-)": one place that writes a tool's text output.
#include <string>

namespace ccvfh::tools {

// `output` "-" writes `text` to stdout (an io::InputError when stdout cannot take it, e.g. a
// closed pipe or a full disk behind a redirect); any other value is a file written atomically.
void writeOutput(const std::string& output, const std::string& text);

}  // namespace ccvfh::tools
