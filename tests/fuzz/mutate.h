// Mutations for the parser fuzz tests: random byte edits of a valid seed, plus the kinds of text
// that broke parsers before (a byte-order mark, huge and non-finite numbers, bracketed keys, deep
// nesting). Deterministic for a seed, so a failure names the iteration that reproduces it.
#pragma once

#include <random>
#include <string>

namespace evmc::test {

inline std::string mutate(std::string s, std::mt19937& rng)
{
    static const char alphabet[] = "0123456789.,-+eE#\n\r\t :\"{}[]truefalsnNaI_";
    static const char* const hostile[] = {"\xEF\xBB\xBF",
                                          "1e308",
                                          "-1e308",
                                          "1e999",
                                          "nan",
                                          "inf",
                                          "-0",
                                          "4294967296",
                                          "99999999999999999999",
                                          "\"[x]\":",
                                          "\"[99999999999999999999]\":",
                                          "[[[[[[[[",
                                          "\"\\u0000\"",
                                          "\xFF\xFE",
                                          "\"evmc-project\"",
                                          "0.000000000000000000001"};
    std::uniform_int_distribution<int> op(0, 4), ch(0, int(sizeof(alphabet)) - 2);
    const int edits = 1 + int(rng() % 6);
    for (int e = 0; e < edits; ++e) {
        const std::size_t at = s.empty() ? 0 : rng() % s.size();
        switch (op(rng)) {
        case 0:
            if (!s.empty()) s.erase(at, 1 + rng() % 4);
            break;
        case 1: s.insert(at, 1, alphabet[ch(rng)]); break;
        case 2:
            if (!s.empty()) s[at] = char(rng() % 256);
            break;
        case 3: s.insert(at, hostile[rng() % (sizeof hostile / sizeof *hostile)]); break;
        default: s.insert(at, s.substr(at, rng() % 12)); break;
        }
    }
    return s;
}

} // namespace evmc::test
