// Feeds arbitrary bytes to the data-set reader. The reader may refuse them (InputError) but must
// never crash, leak, read out of bounds or hit undefined behaviour. Whatever it accepts must also
// survive a round trip: written back and read again, it gives the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "landsite/core/Error.h"
#include "landsite/io/DataSet.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    landsite::Scene scene;
    try {
        scene = landsite::parseDataSet(reinterpret_cast<const char*>(data), size, "fuzz.ppm");
    } catch (const landsite::InputError&) {
        return 0;
    }
    // Any other exception escapes and libFuzzer reports it as a crash, as it should.
    const std::string written = landsite::formatDataSet(scene);
    const landsite::Scene back =
        landsite::parseDataSet(written.data(), written.size(), "written.ppm");
    if (landsite::formatDataSet(back) != written) {
        std::fprintf(stderr, "round trip changed the data set\n");
        std::abort();
    }
    return 0;
}
