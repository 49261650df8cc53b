// `ajar echo` in a build without components/trace (AJAR_PARTS leaves it out): echo decodes
// samples with trace's IDL schemas and CDR decoder (echo.cpp), so here it only says so.
#include <iostream>

#include "inspect.hpp"

namespace ajar::cli {

int echo(const BusOptions&, const EchoOptions& options) {
  std::cerr << "ajar echo " << options.topic << ": this build has no components/trace, whose decoder echo "
            << "prints samples with: add trace to AJAR_PARTS (or leave AJAR_PARTS empty) and rebuild\n";
  return 1;
}

}  // namespace ajar::cli
