// libFuzzer target: the CLI's input reader (host/cli/csv.hpp) on any bytes. Each data line either
// splits into fields or carries an error; every number parse_real accepts is finite; every quoted
// token is printable ASCII and short, so that an error message stays readable.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "csv.hpp"

using kh::cli::InputLine;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    kh::cli::LineReader reader(in);
    InputLine line;
    long last = 0;
    while (reader.next(line)) {
        if (line.number <= last) std::abort();  // line numbers go forward
        last = line.number;
        if (!line.error.empty()) continue;
        if (line.fields.empty()) std::abort();  // a data line has a field, or an error
        for (const std::string& f : line.fields) {
            if (f.empty()) std::abort();
            double v;
            if (kh::cli::parse_real(f, v) && !std::isfinite(v)) std::abort();
            unsigned e, m;
            if (kh::cli::parse_em(f, e, m) && (e > 999 || m > 999)) std::abort();
            const std::string q = kh::cli::quote_token(f);
            if (q.size() > 200) std::abort();
            for (unsigned char c : q)
                if (c < 0x20 || c > 0x7e) std::abort();
        }
    }
    return 0;
}
