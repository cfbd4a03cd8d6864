// offboard/launch/summary_line.h — a process's machine-readable summary line.
//
// Owns the reading of the one line each of the project's processes ends
// with for programs to read (hrp2-rt's `RTSUMMARY k=v ...`): the last line of
// a file that starts with the tag, split into its key=value pairs. Values
// never contain spaces. The launcher reads numbers and modes here, never the
// human summary above it.
#pragma once

#include <map>
#include <string>

#include "rt/core/error.h"

namespace hrp2::launch {

using Summary = std::map<std::string, std::string>;

// The last line of `path` starting with `tag` + ' ' (a tag may be two
// words: "RESULT identify"); an Error naming the file when there is none.
Expected<Summary> readSummaryLine(const std::string& path, const std::string& tag);
// Parses "TAG k=v k=v" whose tag is `tag_words` words; pairs without '=' are an Error.
Expected<Summary> parseSummaryLine(const std::string& line, std::size_t tag_words = 1);
// A key's value as a number; an Error naming the key when it is missing or not a number.
Expected<double> summaryNumber(const Summary& s, const std::string& key);

}  // namespace hrp2::launch
