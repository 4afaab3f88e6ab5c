// A small XML well-formedness checker for the report's tests: balanced and properly nested
// tags, quoted attributes without duplicates, valid entity references, one root element. It
// also lists every element with its attributes, so a test can count the data points of a plot.
// Not a validating parser: enough to prove an SVG opens in any XML reader.
#pragma once

#include <cctype>
#include <map>
#include <string>
#include <vector>

namespace fixdec::test {

struct XmlElement {
    std::string name;
    std::map<std::string, std::string> attributes;  // values with entities left as written
    int depth = 0;
    bool has_class(const std::string& c) const
    {
        const auto it = attributes.find("class");
        if (it == attributes.end()) return false;
        std::string word;
        for (char ch : it->second + " ") {
            if (ch == ' ') {
                if (word == c) return true;
                word.clear();
            } else {
                word += ch;
            }
        }
        return false;
    }
    std::string attribute(const std::string& a) const
    {
        const auto it = attributes.find(a);
        return it == attributes.end() ? std::string() : it->second;
    }
};

struct XmlCheck {
    std::string error;  // empty: well-formed
    std::vector<XmlElement> elements;
    bool ok() const { return error.empty(); }
};

namespace xml_detail {
inline bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
inline bool name_char(char c)
{
    return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
}
// Checks the entity references of character data or an attribute value.
inline bool entities_valid(const std::string& s, std::string& why)
{
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '<') {
            why = "raw '<' in text or attribute";
            return false;
        }
        if (s[i] != '&') continue;
        const auto semi = s.find(';', i);
        if (semi == std::string::npos) {
            why = "unterminated entity";
            return false;
        }
        const std::string e = s.substr(i + 1, semi - i - 1);
        bool good = e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos";
        if (!good && e.size() > 1 && e[0] == '#') {
            good = true;
            const bool hex = e[1] == 'x';
            for (std::size_t k = hex ? 2 : 1; k < e.size(); ++k)
                if (!(hex ? std::isxdigit(static_cast<unsigned char>(e[k]))
                          : std::isdigit(static_cast<unsigned char>(e[k]))))
                    good = false;
            if (e.size() == (hex ? 2u : 1u)) good = false;
        }
        if (!good) {
            why = "unknown entity &" + e + ";";
            return false;
        }
        i = semi;
    }
    return true;
}
}  // namespace xml_detail

inline XmlCheck check_xml(const std::string& s)
{
    using namespace xml_detail;
    XmlCheck r;
    std::vector<std::string> open;
    int roots = 0;
    std::size_t i = 0;
    auto fail = [&](const std::string& why) {
        r.error = why + " at offset " + std::to_string(i);
        return r;
    };
    if (s.rfind("<?xml", 0) == 0) {
        const auto end = s.find("?>");
        if (end == std::string::npos) return fail("unterminated XML declaration");
        i = end + 2;
    }
    while (i < s.size()) {
        if (s[i] != '<') {
            const auto next = s.find('<', i);
            const std::string text = s.substr(i, next == std::string::npos ? std::string::npos : next - i);
            std::string why;
            if (!entities_valid(text, why)) return fail(why);
            bool blank = true;
            for (char c : text)
                if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
            if (open.empty() && !blank) return fail("text outside the root element");
            if (next == std::string::npos) break;
            i = next;
            continue;
        }
        if (s.compare(i, 4, "<!--") == 0) {
            const auto end = s.find("-->", i + 4);
            if (end == std::string::npos) return fail("unterminated comment");
            i = end + 3;
            continue;
        }
        if (s.compare(i, 2, "</") == 0) {
            std::size_t k = i + 2;
            std::string name;
            while (k < s.size() && name_char(s[k])) name += s[k++];
            while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
            if (k >= s.size() || s[k] != '>') return fail("malformed closing tag");
            if (open.empty() || open.back() != name) return fail("closing tag </" + name + "> does not match");
            open.pop_back();
            i = k + 1;
            continue;
        }
        std::size_t k = i + 1;
        if (k >= s.size() || !name_start(s[k])) return fail("malformed tag");
        XmlElement e;
        while (k < s.size() && name_char(s[k])) e.name += s[k++];
        bool self_closing = false;
        while (true) {
            while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
            if (k >= s.size()) return fail("unterminated tag <" + e.name + ">");
            if (s[k] == '>') {
                ++k;
                break;
            }
            if (s.compare(k, 2, "/>") == 0) {
                self_closing = true;
                k += 2;
                break;
            }
            if (!name_start(s[k])) return fail("malformed attribute in <" + e.name + ">");
            std::string an;
            while (k < s.size() && name_char(s[k])) an += s[k++];
            if (k >= s.size() || s[k] != '=') return fail("attribute " + an + " without a value");
            ++k;
            if (k >= s.size() || (s[k] != '"' && s[k] != '\'')) return fail("unquoted attribute " + an);
            const char q = s[k++];
            const auto end = s.find(q, k);
            if (end == std::string::npos) return fail("unterminated attribute " + an);
            const std::string value = s.substr(k, end - k);
            std::string why;
            if (!entities_valid(value, why)) return fail(why + " in attribute " + an);
            if (e.attributes.count(an)) return fail("duplicate attribute " + an);
            e.attributes[an] = value;
            k = end + 1;
            if (k < s.size() && !std::isspace(static_cast<unsigned char>(s[k])) && s[k] != '>' && s[k] != '/')
                return fail("no space between attributes");
        }
        if (open.empty()) {
            if (++roots > 1) return fail("more than one root element");
        }
        e.depth = static_cast<int>(open.size());
        r.elements.push_back(e);
        if (!self_closing) open.push_back(e.name);
        i = k;
    }
    if (!open.empty()) {
        r.error = "unclosed element <" + open.back() + ">";
        return r;
    }
    if (roots != 1) r.error = "no root element";
    return r;
}

}  // namespace fixdec::test
