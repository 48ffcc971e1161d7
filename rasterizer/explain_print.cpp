// `linework explain`: reports as text, markdown or JSON. Every number is
// printed in the shortest form that reads back to the same double, so a
// reader can check it to the last bit.
#include <charconv>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "explain.hpp"

namespace lw::explain {

Val Val::num(double x) { Val r; r.kind = Kind::num; r.v = {x}; return r; }
Val Val::vec(dvec2 p) { Val r; r.kind = Kind::vec; r.v = {p.x, p.y}; return r; }
Val Val::vec(dvec3 p) { Val r; r.kind = Kind::vec; r.v = {p.x, p.y, p.z}; return r; }
Val Val::list(std::vector<double> xs) { Val r; r.kind = Kind::vec; r.v = std::move(xs); return r; }
Val Val::integer(long long n) { Val r; r.kind = Kind::integer; r.i = n; return r; }
Val Val::flag(bool f) { Val r; r.kind = Kind::flag; r.b = f; return r; }
Val Val::str(std::string text) { Val r; r.kind = Kind::str; r.s = std::move(text); return r; }

void Report::section(std::string key, std::string title_text) {
    Line l;
    l.kind = Line::Kind::section;
    l.key = std::move(key);
    l.label = std::move(title_text);
    lines.push_back(std::move(l));
}

void Report::value(std::string key, std::string label, std::string formula, Val v, std::string remark) {
    Line l;
    l.kind = Line::Kind::value;
    l.key = std::move(key);
    l.label = std::move(label);
    l.formula = std::move(formula);
    l.val = std::move(v);
    l.text = std::move(remark);
    lines.push_back(std::move(l));
}

void Report::note(std::string text) {
    Line l;
    l.kind = Line::Kind::note;
    l.text = std::move(text);
    lines.push_back(std::move(l));
}

Line& Report::table(std::string key, std::vector<std::string> columns, std::vector<std::string> column_keys) {
    Line l;
    l.kind = Line::Kind::table;
    l.key = std::move(key);
    l.columns = std::move(columns);
    l.column_keys = std::move(column_keys);
    lines.push_back(std::move(l));
    return lines.back();
}

Format parse_format(std::string_view name) {
    if (name == "text") return Format::text;
    if (name == "markdown") return Format::markdown;
    if (name == "json") return Format::json;
    throw Error("--format: text, markdown or json, not '" + std::string(name) + "'");
}

std::string num_text(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    if (x == 0.0) return "0";
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);  // shortest round trip
    return std::string(buf, res.ptr);
}

namespace {

std::string val_text(const Val& v) {
    switch (v.kind) {
        case Val::Kind::none: return "—";
        case Val::Kind::num: return num_text(v.v[0]);
        case Val::Kind::vec: {
            if (v.v.empty()) return "none";
            std::string s = "(";
            for (size_t k = 0; k < v.v.size(); ++k) s += (k ? ", " : "") + num_text(v.v[k]);
            return s + ")";
        }
        case Val::Kind::integer: return std::to_string(v.i);
        case Val::Kind::flag: return v.b ? "yes" : "no";
        case Val::Kind::str: return v.s;
    }
    return "";
}

// Columns a string takes on a terminal: code points, less combining marks
// (U+0300..U+036F, as in t̂).
size_t width(const std::string& s) {
    size_t n = 0;
    for (size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if ((c & 0xC0) == 0x80) continue;  // continuation byte
        const auto c1 = i + 1 < s.size() ? static_cast<unsigned char>(s[i + 1]) : 0u;
        if ((c == 0xCC && c1 >= 0x80) || (c == 0xCD && c1 <= 0xAF)) continue;  // combining
        ++n;
    }
    return n;
}

std::string pad(const std::string& s, size_t w) { return s + std::string(w > width(s) ? w - width(s) : 0, ' '); }

std::string table_text(const Line& t, bool markdown) {
    auto cell = [&](const std::string& s) {
        if (!markdown) return s;
        std::string e;
        for (char c : s) e += c == '|' ? std::string("\\|") : std::string(1, c);
        return e;
    };
    std::vector<size_t> w(t.columns.size());
    for (size_t c = 0; c < w.size(); ++c) w[c] = width(cell(t.columns[c]));
    for (const auto& row : t.rows)
        for (size_t c = 0; c < w.size(); ++c) w[c] = std::max(w[c], width(cell(val_text(row[c]))));
    auto row_text = [&](auto get) {
        std::string s = markdown ? "|" : "  ";
        for (size_t c = 0; c < w.size(); ++c) {
            if (markdown || c) s += markdown ? " " : "  ";
            s += pad(get(c), w[c]);
            if (markdown) s += " |";
        }
        while (!markdown && !s.empty() && s.back() == ' ') s.pop_back();
        return s + "\n";
    };
    std::string out = row_text([&](size_t c) { return cell(t.columns[c]); });
    out += row_text([&](size_t c) { return std::string(w[c], '-'); });
    for (const auto& row : t.rows) out += row_text([&](size_t c) { return cell(val_text(row[c])); });
    return out;
}

std::string text_or_markdown(const Report& r, bool md) {
    std::string out = md ? "# " + r.title + "\n" : r.title + "\n" + std::string(width(r.title), '=') + "\n";
    // Label and formula widths per section, so the '=' signs line up.
    size_t lw = 0, fw = 0;
    auto widths_from = [&](size_t i) {
        lw = fw = 0;
        for (size_t j = i; j < r.lines.size() && r.lines[j].kind != Line::Kind::section; ++j)
            if (r.lines[j].kind == Line::Kind::value) {
                lw = std::max(lw, width(r.lines[j].label));
                fw = std::max(fw, width(r.lines[j].formula));
            }
    };
    widths_from(0);
    for (size_t i = 0; i < r.lines.size(); ++i) {
        const Line& l = r.lines[i];
        switch (l.kind) {
            case Line::Kind::section:
                out += md ? "\n## " + l.label + "\n\n" : "\n" + l.label + "\n";
                widths_from(i + 1);
                break;
            case Line::Kind::value: {
                std::string s;
                if (md) {
                    s = "- **" + l.label + "**" + (l.formula.empty() ? "" : " = " + l.formula) + " = `" +
                        val_text(l.val) + "`" + (l.text.empty() ? "" : " — " + l.text);
                } else {
                    s = "  " + pad(l.label, lw) + (!fw ? "" : l.formula.empty() ? "   " + pad("", fw) : " = " + pad(l.formula, fw)) + " = " + val_text(l.val);
                    if (!l.text.empty()) s += "   " + l.text;
                }
                out += s + "\n";
                break;
            }
            case Line::Kind::note:
                if (md) {  // one paragraph, its lines kept apart by hard breaks
                    out += "\n";
                    for (char c : l.text) out += c == '\n' ? std::string("  \n") : std::string(1, c);
                    out += "\n\n";
                }
                else {
                    size_t at = 0;  // indent every line of the note
                    while (at <= l.text.size()) {
                        const size_t nl = std::min(l.text.find('\n', at), l.text.size());
                        out.append("  ").append(l.text, at, nl - at).append("\n");
                        at = nl + 1;
                    }
                }
                break;
            case Line::Kind::table:
                if (l.rows.empty()) break;  // a note says so
                if (md) out += "\n";
                out += table_text(l, md);
                break;
        }
    }
    return out;
}

using ojson = nlohmann::ordered_json;

ojson val_json(const Val& v) {
    auto finite = [](double x) { return std::isfinite(x) ? ojson(x == 0.0 ? 0.0 : x) : ojson(nullptr); };
    switch (v.kind) {
        case Val::Kind::none: return nullptr;
        case Val::Kind::num: return finite(v.v[0]);
        case Val::Kind::vec: {
            ojson a = ojson::array();
            for (double x : v.v) a.push_back(finite(x));
            return a;
        }
        case Val::Kind::integer: return v.i;
        case Val::Kind::flag: return v.b;
        case Val::Kind::str: return v.s;
    }
    return nullptr;
}

std::string json_text(const Report& r) {
    ojson root;
    root["title"] = r.title;
    ojson* obj = &root;
    for (const Line& l : r.lines) {
        switch (l.kind) {
            case Line::Kind::section:
                obj = l.key.empty() ? &root : &(root[l.key] = ojson::object());
                break;
            case Line::Kind::value: (*obj)[l.key] = val_json(l.val); break;
            case Line::Kind::note: (*obj)["notes"].push_back(l.text); break;
            case Line::Kind::table: {
                ojson rows = ojson::array();
                for (const auto& row : l.rows) {
                    ojson o;
                    for (size_t c = 0; c < l.column_keys.size(); ++c) o[l.column_keys[c]] = val_json(row[c]);
                    rows.push_back(std::move(o));
                }
                (*obj)[l.key] = std::move(rows);
                break;
            }
        }
    }
    return root.dump(1) + "\n";
}

}  // namespace

std::string print(const Report& r, Format f) {
    switch (f) {
        case Format::text: return text_or_markdown(r, false);
        case Format::markdown: return text_or_markdown(r, true);
        case Format::json: return json_text(r);
    }
    return "";
}

}  // namespace lw::explain
