// The CSV form of a results file, for simulators that cannot write .svr
// (the form, with examples: docs/results-format.md).
//
//   # field,stress,MPa
//   # plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003
//   frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1
//   0,0,0,-0.00435,0,0,0.00435,0,0,0,0,0,0,0,0,0,0
//
// Several fields name their columns (stress.f0 ... contact.g1, one '# field' line each);
// bodies come as '# body_type,NAME,pin|sheave|mesh,...' lines and a second table after the
// plate rows: frame_time,body,type,x,y,z,qw,qx,qy,qz[,field].
//
//   auto source = readCsvResults("chain.csv");   // all of it, in memory
//   writeCsvResults("out.csv", *source);
//
// Every error is a FormatError of one line naming the file, the line and the column where
// they apply: "chain.csv: line 12, column phi1: 'x' is not a number". Numbers that parse
// but are NaN or Inf in a state are kept, as in .svr files (findInvalidPlates finds them).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "chain/memory_source.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"  // hasExtension

namespace stripview {

// Reads and checks a whole CSV file, at most kMaxCsvBytes (io/input_file.hpp). Throws
// FormatError (also when it cannot be read, or is not a regular file).
std::unique_ptr<MemorySource> readCsvResults(const std::string& path);
// The same over text already in memory; `name` leads every message.
std::unique_ptr<MemorySource> parseCsvResults(const std::string& text, const std::string& name);

// Either form by the file name: ".csv" (any case) as CSV, anything else as .svr (whose magic
// tells when it is neither). An http:// or https:// URL is read over HTTP: a .svr by range
// requests (io/http_file.hpp), a .csv whole. Throws FormatError (also for a URL that names
// nothing readable: HTTP 4xx), HttpError for the network's or the server's failures.
std::unique_ptr<FrameSource> openResults(const std::string& path);

// Writes every frame of `source` in the CSV form, numbers in the shortest form that reads
// back to the same double. All or nothing, as writeResults. Throws FormatError when a type
// name cannot be written (a comma, surrounding spaces) or the source breaks validateChainInfo.
void writeCsvResults(const std::string& path, FrameSource& source,
                     const std::function<void(size_t done, size_t total)>& progress = {},
                     const OutputOptions& options = {});

}  // namespace stripview
