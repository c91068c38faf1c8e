#include "script/turkish_numbers.h"

#include <array>
#include <cstdint>
#include <vector>

namespace yuz {

namespace {

constexpr std::array<const char*, 10> kOnes{"sıfır", "bir",  "iki",  "üç",    "dört",
                                            "beş",   "altı", "yedi", "sekiz", "dokuz"};
constexpr std::array<const char*, 10> kTens{"",     "on",     "yirmi",  "otuz",   "kırk",
                                            "elli", "altmış", "yetmiş", "seksen", "doksan"};
// 10^3, 10^6, 10^9, 10^12
constexpr std::array<const char*, 5> kScales{"", "bin", "milyon", "milyar", "trilyon"};

void append(std::vector<std::string>& words, const char* w) {
    words.emplace_back(w);
}

// 1..999
void say_hundreds(int n, std::vector<std::string>& words) {
    const int h = n / 100, t = (n / 10) % 10, o = n % 10;
    if (h > 1) append(words, kOnes[h]);
    if (h > 0) append(words, "yüz");  // "yüz", not "bir yüz"
    if (t > 0) append(words, kTens[t]);
    if (o > 0) append(words, kOnes[o]);
}

}  // namespace

std::optional<std::string> turkish_number_words(std::string_view digits) {
    if (digits.empty()) return std::nullopt;
    for (char c : digits)
        if (c < '0' || c > '9') return std::nullopt;
    std::vector<std::string> words;
    if (digits.size() > 1 && digits[0] == '0') {
        for (char c : digits) append(words, kOnes[c - '0']);
    } else {
        if (digits.size() > kMaxNumberDigits) return std::nullopt;
        std::uint64_t n = 0;
        for (char c : digits) n = n * 10 + static_cast<std::uint64_t>(c - '0');
        if (n == 0) {
            append(words, kOnes[0]);
        } else {
            std::array<int, 5> groups{};
            for (auto& g : groups) {
                g = static_cast<int>(n % 1000);
                n /= 1000;
            }
            for (int k = 4; k >= 0; --k) {
                const int g = groups[k];
                if (g == 0) continue;
                if (k == 1 && g == 1) {
                    append(words, "bin");  // "bin", not "bir bin"
                    continue;
                }
                say_hundreds(g, words);
                if (k > 0) append(words, kScales[k]);
            }
        }
    }
    std::string out;
    for (const auto& w : words) {
        if (!out.empty()) out += ' ';
        out += w;
    }
    return out;
}

}  // namespace yuz
