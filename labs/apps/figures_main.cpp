// rasterlab_figures: runs every registered figure (or those of the labs named)
// and writes out/figures/labNN/<name>.png plus the gallery out/figures/index.html.
//
//   rasterlab_figures [--out DIR] [--lab N]... [--list]
//
// Figures run the labs of the current build, so a student sees their own code's
// figures; a figure whose lab is not implemented yet is reported, not fatal.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include "rasterlab/error.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/timer.hpp"

namespace fs = std::filesystem;
using namespace rasterlab;

namespace {

std::string html_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string lab_dir(int lab) { return fmt::format("lab{:02d}", lab); }

struct Outcome {
    std::string status;  // "ok", "not implemented", "failed"
    std::string message;
    std::vector<std::string> notes;
};

// The gallery lists every registered figure whose picture exists, so running the
// figures of one lab keeps the others' entries.
void write_gallery(const fs::path& out, const std::vector<Figure>& figures,
                   const std::map<std::string, Outcome>& outcomes) {
    std::ofstream f(out / "index.html");
    if (!f) throw InputError((out / "index.html").string(), "cannot write the gallery");
    f << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
         "<title>rasterlab figures</title>\n<style>\n"
         "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}\n"
         "figure{display:inline-block;vertical-align:top;width:360px;margin:0 1em 1.5em 0}\n"
         "figure img{width:100%;border:1px solid #ccc}\nfigcaption{font-size:90%}\n"
         "code{font-size:85%;color:#555}\n.note{color:#555;font-size:85%}\n.missing{color:#a00}\n"
         "</style></head><body>\n<h1>rasterlab figures</h1>\n"
         "<p>Made by <code>./lab figures</code>. Each picture is drawn by the labs of the build that ran it.</p>\n";
    int current = -1;
    for (const Figure& fig : figures) {
        if (fig.lab != current) {
            if (current != -1) f << "</section>\n";
            current = fig.lab;
            f << fmt::format("<section id=\"{0}\"><h2>Lab {1}</h2>\n", lab_dir(fig.lab), fig.lab);
        }
        std::string rel = lab_dir(fig.lab) + "/" + fig.name + ".png";
        f << "<figure>";
        auto it = outcomes.find(fig.name);
        if (fs::exists(out / rel)) {
            f << fmt::format("<a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a>", rel, html_escape(fig.name));
        } else {
            std::string why = it != outcomes.end() ? it->second.status : "not generated yet";
            f << "<p class=\"missing\">(" << html_escape(why) << ")</p>";
        }
        f << "<figcaption><code>" << html_escape(fig.name) << "</code>: " << html_escape(fig.caption);
        if (it != outcomes.end())
            for (const std::string& n : it->second.notes) f << "<br><span class=\"note\">" << html_escape(n) << "</span>";
        f << "</figcaption></figure>\n";
    }
    if (current != -1) f << "</section>\n";
    f << "</body></html>\n";
}

int usage(int code) {
    std::cerr << "usage: rasterlab_figures [--out DIR] [--lab N]... [--list]\n";
    return code;
}

}  // namespace

int main(int argc, char** argv) {
    fs::path out = "out/figures";
    std::set<int> labs;
    bool list = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--out" && i + 1 < argc) {
            out = argv[++i];
        } else if (a == "--lab" && i + 1 < argc) {
            char* end = nullptr;
            long n = std::strtol(argv[++i], &end, 10);
            std::set<int> with_figures;
            for (const Figure& f : registered_figures()) with_figures.insert(f.lab);
            if (*end != '\0' || !with_figures.count(static_cast<int>(n))) {
                std::string known;
                for (int k : with_figures) known += (known.empty() ? "" : " ") + std::to_string(k);
                std::cerr << "rasterlab figures: --lab " << argv[i] << ": not a lab with figures (" << known << ")\n";
                return 2;
            }
            labs.insert(static_cast<int>(n));
        } else if (a == "--list") {
            list = true;
        } else if (a == "-h" || a == "--help") {
            return usage(0);
        } else {
            std::cerr << "rasterlab figures: unknown option '" << a << "'\n";
            return usage(2);
        }
    }

    std::vector<Figure> figures = registered_figures();
    if (list) {
        for (const Figure& f : figures) std::cout << f.lab << "  " << f.name << "  " << f.caption << "\n";
        return 0;
    }
    std::map<std::string, Outcome> outcomes;
    int ran = 0, failed = 0, missing = 0;
    try {
        fs::create_directories(out);
        for (const Figure& fig : figures) {
            if (!labs.empty() && !labs.count(fig.lab)) continue;
            FigureContext ctx{out / lab_dir(fig.lab), fig.name, {}};
            fs::create_directories(ctx.dir);
            Timer t;
            Outcome o;
            try {
                fig.fn(ctx);
                if (!fs::exists(ctx.png())) throw Error(ctx.png().string() + ": the figure wrote no picture");
                o.status = "ok";
                ++ran;
                std::cout << fmt::format("  lab {}  {:<36} {:8.0f} ms  {}\n", fig.lab, fig.name, t.ms(),
                                         ctx.png().string());
            } catch (const NotImplemented& e) {
                o.status = "not implemented";
                o.message = e.what();
                ++missing;
                std::cout << fmt::format("  lab {}  {:<36} not implemented yet ({})\n", fig.lab, fig.name, e.what());
            } catch (const std::exception& e) {
                o.status = "failed";
                o.message = e.what();
                ++failed;
                std::cerr << fmt::format("  lab {}  {:<36} FAILED: {}\n", fig.lab, fig.name, e.what());
            }
            o.notes = ctx.notes;
            outcomes[fig.name] = o;
        }
        write_gallery(out, figures, outcomes);
    } catch (const std::exception& e) {
        std::cerr << "rasterlab figures: " << e.what() << "\n";
        return 1;
    }
    std::cout << fmt::format("{} figures written, {} not implemented, {} failed; gallery: {}\n", ran, missing,
                             failed, (out / "index.html").string());
    return failed ? 1 : 0;
}
