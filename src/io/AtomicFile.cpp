// One file is a set of one: written unnamed, flushed, then given its name (OutputSet.h).
#include "landsite/io/AtomicFile.h"

#include "landsite/io/OutputSet.h"

namespace landsite {

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes, bool overwrite) {
    OutputSet set(overwrite);
    set.add(path.string(), bytes);
    set.place();
}

}  // namespace landsite
