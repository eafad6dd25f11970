#include "core/mapping/name_normalizer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace rigscope {

namespace {

// Japanese body words of MMD rigs, longest first so that 足首 wins over 足 and 首.
constexpr std::array<std::pair<std::string_view, std::string_view>, 30> kJapanese = {{
    {"全ての親", " master "},
    {"上半身", " upper body "},
    {"下半身", " lower body "},
    {"キャンセル", " cancel "},
    {"センター", " center "},
    {"グルーブ", " groove "},
    {"人差指", " index "},
    {"人指", " index "},
    {"親指", " thumb "},
    {"中指", " middle "},
    {"薬指", " ring "},
    {"小指", " pinky "},
    {"手首", " wrist "},
    {"足首", " ankle "},
    {"つま先", " toe "},
    {"ひじ", " elbow "},
    {"ひざ", " knee "},
    {"両目", " eyes "},
    {"捩", " twist "},
    {"肩", " shoulder "},
    {"腕", " arm "},
    {"手", " hand "},
    {"足", " leg "},
    {"首", " neck "},
    {"頭", " head "},
    {"目", " eye "},
    {"腰", " waist "},
    {"先", " tip "},
    {"左", " left "},
    {"右", " right "},
}};

// Body words a glued l/r prefix may stand before (`lthigh`, `rhand`, `lshldr`).
constexpr std::array<std::string_view, 22> kGluable = {
    "thigh",    "shin",   "calf", "foot",  "toe",   "hand",  "arm", "forearm", "upperarm", "shoulder", "shldr",
    "clavicle", "collar", "knee", "elbow", "wrist", "ankle", "leg", "upleg",   "hip",      "ball",     "uparm",
};

std::string replaceAll(std::string text, std::string_view from, std::string_view to)
{
    std::size_t at = 0;
    while ((at = text.find(from, at)) != std::string::npos) {
        text.replace(at, from.size(), to);
        at += to.size();
    }
    return text;
}

// Full-width ASCII forms (EF BC 81 .. EF BD 9E) and U+3000 to ASCII.
std::string foldFullWidth(std::string_view in)
{
    std::string out;
    out.reserve(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        const auto c0 = static_cast<unsigned char>(in[i]);
        if (i + 2 < in.size()) {
            const auto c1 = static_cast<unsigned char>(in[i + 1]);
            const auto c2 = static_cast<unsigned char>(in[i + 2]);
            const unsigned code = ((c0 & 0x0Fu) << 12) | ((c1 & 0x3Fu) << 6) | (c2 & 0x3Fu);
            if ((c0 & 0xF0u) == 0xE0u && (c1 & 0xC0u) == 0x80u && (c2 & 0xC0u) == 0x80u) {
                if (code >= 0xFF01 && code <= 0xFF5E) {
                    out.push_back(static_cast<char>(code - 0xFF01 + 0x21));
                    i += 2;
                    continue;
                }
                if (code == 0x3000) {
                    out.push_back(' ');
                    i += 2;
                    continue;
                }
            }
        }
        out.push_back(static_cast<char>(c0));
    }
    return out;
}

bool isAsciiAlnum(char c)
{
    const auto u = static_cast<unsigned char>(c);
    return u < 0x80 && std::isalnum(u);
}

std::vector<std::string> splitTokens(std::string_view text)
{
    std::vector<std::string> tokens;
    std::string current;
    auto flush = [&] {
        if (!current.empty()) {
            std::string lower = current;
            std::transform(lower.begin(), lower.end(), lower.begin(),
                           [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
            tokens.push_back(std::move(lower));
            current.clear();
        }
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (!isAsciiAlnum(c)) {
            flush();
            continue;
        }
        if (!current.empty()) {
            const char prev = current.back();
            const bool prevDigit = std::isdigit(static_cast<unsigned char>(prev)) != 0;
            const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
            const bool upper = std::isupper(static_cast<unsigned char>(c)) != 0;
            const bool prevLower = std::islower(static_cast<unsigned char>(prev)) != 0;
            const bool prevUpper = std::isupper(static_cast<unsigned char>(prev)) != 0;
            const bool nextLower = i + 1 < text.size() && std::islower(static_cast<unsigned char>(text[i + 1])) != 0;
            if (prevDigit != digit || (upper && prevLower) || (upper && prevUpper && nextLower))
                flush();
        }
        current.push_back(c);
    }
    flush();
    return tokens;
}

} // namespace

NormalizedName normalizeBoneName(std::string_view name)
{
    std::string text = foldFullWidth(name);
    const std::size_t namespaceEnd = text.find_last_of(":|");
    if (namespaceEnd != std::string::npos)
        text.erase(0, namespaceEnd + 1);
    for (const auto& [from, to] : kJapanese)
        text = replaceAll(std::move(text), from, to);

    NormalizedName out;
    bool left = false;
    bool right = false;
    for (std::string& token : splitTokens(text)) {
        if (token == "left" || token == "l" || token == "lft" || token == "lf") {
            left = true;
            continue;
        }
        if (token == "right" || token == "r" || token == "rt" || token == "rgt") {
            right = true;
            continue;
        }
        // All-lowercase exports glue the side on: leftupleg, rightforearm.
        for (const std::string_view word : {std::string_view("left"), std::string_view("right")}) {
            if (token.size() > word.size() + 1 && std::string_view(token).substr(0, word.size()) == word) {
                (word == "left" ? left : right) = true;
                token.erase(0, word.size());
            }
        }
        if (token.size() > 1 && (token[0] == 'l' || token[0] == 'r')) {
            const std::string_view rest = std::string_view(token).substr(1);
            if (std::find(kGluable.begin(), kGluable.end(), rest) != kGluable.end()) {
                (token[0] == 'l' ? left : right) = true;
                out.tokens.emplace_back(rest);
                continue;
            }
        }
        out.tokens.push_back(std::move(token));
    }
    out.sideFromName = left != right;
    out.sideConflict = left && right;
    out.side = !out.sideFromName ? BodySide::Center : (left ? BodySide::Left : BodySide::Right);
    return out;
}

void stripCommonLeadingTokens(std::vector<NormalizedName>& names)
{
    const NormalizedName* first = nullptr;
    std::size_t shared = 0;
    for (const NormalizedName& name : names) {
        if (name.tokens.empty())
            continue;
        if (!first) {
            first = &name;
            shared = name.tokens.size();
            continue;
        }
        std::size_t common = 0;
        while (common < shared && common < name.tokens.size() && name.tokens[common] == first->tokens[common])
            ++common;
        shared = common;
    }
    if (!first || shared == 0)
        return;
    for (NormalizedName& name : names) {
        if (name.tokens.empty())
            continue;
        const std::size_t drop = std::min(shared, name.tokens.size() - 1);
        name.tokens.erase(name.tokens.begin(), name.tokens.begin() + static_cast<std::ptrdiff_t>(drop));
    }
}

} // namespace rigscope
