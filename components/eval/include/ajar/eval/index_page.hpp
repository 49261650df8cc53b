// `ajar eval --report DIR` writes DIR/index.html: one self-contained page (inline SVG, no script,
// no network) with the campaign's options, the tables of tables.hpp, the success per handle type
// and per direction as bars, histograms of the time to open and of the peak force, and one line
// per trial linking its own report (traces/<stem>.html, `ajar report` of its trace) and files.
#pragma once

#include <string>

#include "config/eval.pb.h"

namespace ajar::eval {

std::string index_page(const ajar::config::EvalReport& report);

/// A trial's report page, relative to the report folder ("" when it has no trace).
std::string trial_page_of(const ajar::config::Trial& trial);

}  // namespace ajar::eval
