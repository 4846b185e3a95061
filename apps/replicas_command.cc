#include "apps/replicas_command.h"

#include "analysis/replica_statistics.h"
#include "apps/option_number.h"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace floe::apps
{
  const char *replicas_usage = R"(floe replicas — statistics over replica runs (docs/validation.md)

usage: floe replicas --group LABEL ITEM [ITEM ...] [--group LABEL ITEM ...] [options]

  ITEM is a run's output directory (its ice_load_analysis.json, written by
  floe run, floe analyse and floe study), or numbers in kN separated by
  commas (137.5,122.6,119.8) for runs whose directories are gone.

options:
  --quantity max|held|mean-peak
                  which number of each run: the largest load sample
                  (max_load_N, default), the load held for the hold time
                  (held_max_N), or the mean of the load peaks (mean_peak_N)
  --band LO,HI    count the runs inside LO..HI kN (a registered band, e.g. the
                  measured maximum's ±25%) and say whether each mean lies in it
  --confidence C  level of the mean's interval (default 0.95)
  --out FILE.md   also write the tables there

Prints, per group: runs, mean, sample standard deviation, standard error,
the mean's interval (Student's t on n - 1 degrees of freedom), the range and
the runs in the band; then Welch's t test of each group against the one
before (unequal spreads: difference, t, Welch-Satterthwaite degrees of
freedom, two-sided p), and a one-way analysis of variance over all groups
(F, its degrees of freedom, p, the pooled deviation).
)";

  namespace
  {
    struct Group
    {
      std::string         label;
      std::vector<double> values; ///< kN
      std::vector<std::string> sources;
    };

    struct Options
    {
      std::vector<Group> groups;
      std::string        quantity = "max";
      bool               has_band = false;
      double             band_low = 0, band_high = 0; ///< kN
      double             confidence = 0.95;
      std::string        out;
    };

    std::string json_key(const std::string &quantity)
    {
      if (quantity == "max")
        return "max_load_N";
      if (quantity == "held")
        return "held_max_N";
      if (quantity == "mean-peak")
        return "mean_peak_N";
      throw std::invalid_argument("--quantity takes max, held or mean-peak, got '" + quantity + "'");
    }

    /// Numbers "a,b,c" in kN, or nothing if the item is not a number list.
    bool parse_numbers(const std::string &item, std::vector<double> &out)
    {
      std::vector<double> v;
      std::stringstream   in(item);
      for (std::string part; std::getline(in, part, ',');)
        {
          const auto first = part.find_first_not_of(' ');
          if (first == std::string::npos)
            return false;
          part = part.substr(first, part.find_last_not_of(' ') - first + 1);
          try
            {
              std::size_t  used = 0;
              const double x    = std::stod(part, &used);
              if (used != part.size())
                return false;
              v.push_back(x);
            }
          catch (const std::exception &)
            {
              return false;
            }
        }
      if (v.empty())
        return false;
      out.insert(out.end(), v.begin(), v.end());
      return true;
    }

    /// One run's number from its ice_load_analysis.json, in kN.
    double read_run(const std::string &directory, const std::string &quantity)
    {
      const std::filesystem::path file = std::filesystem::path(directory) / "ice_load_analysis.json";
      if (!std::filesystem::exists(file))
        throw std::invalid_argument(
          "'" + directory + "' is neither numbers in kN nor a run's directory: " + file.string() +
          " does not exist (floe analyse CASE.prm --set Output/Directory=" + directory +
          " writes it for a finished field run)");
      boost::property_tree::ptree tree;
      try
        {
          boost::property_tree::read_json(file.string(), tree);
        }
      catch (const std::exception &e)
        {
          throw std::invalid_argument(file.string() + " cannot be read as JSON (" + e.what() +
                                      "); rerun floe analyse on that run");
        }
      const std::string key   = json_key(quantity);
      const auto        value = tree.get_optional<double>(key);
      if (!value)
        throw std::invalid_argument(file.string() + " has no number '" + key +
                                    "' (written by an older floe?); rerun floe analyse on that run");
      return *value / 1e3;
    }

    Options parse(int argc, char **argv)
    {
      Options o;
      for (int k = 2; k < argc; ++k)
        {
          const std::string a = argv[k];
          auto              value = [&]() -> std::string {
            if (k + 1 >= argc)
              throw std::invalid_argument(a + " needs a value");
            return argv[++k];
          };
          if (a == "--group")
            {
              Group g;
              g.label = value();
              if (g.label.empty() || g.label[0] == '-')
                throw std::invalid_argument("--group needs a label before its runs, got '" +
                                            g.label + "'");
              o.groups.push_back(g);
            }
          else if (a == "--quantity")
            {
              o.quantity = value();
              json_key(o.quantity); // refuses an unknown one now
            }
          else if (a == "--band")
            {
              const std::string v = value();
              std::vector<double> b;
              if (!parse_numbers(v, b) || b.size() != 2 || !(b[0] < b[1]))
                throw std::invalid_argument("--band takes LO,HI in kN with LO < HI, got '" + v +
                                            "'");
              o.has_band  = true;
              o.band_low  = b[0];
              o.band_high = b[1];
            }
          else if (a == "--confidence")
            o.confidence = parse_option_number("--confidence", value());
          else if (a == "--out")
            o.out = value();
          else if (a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])))
            throw std::invalid_argument("floe replicas: unknown option '" + a +
                                        "' (floe replicas --help)");
          else
            {
              if (o.groups.empty())
                throw std::invalid_argument("'" + a + "' comes before any --group LABEL");
              o.groups.back().sources.push_back(a);
            }
        }
      if (o.groups.empty())
        throw std::invalid_argument("floe replicas needs at least one --group LABEL ITEM...");
      if (!(o.confidence > 0 && o.confidence < 1))
        throw std::invalid_argument("--confidence lies between 0 and 1, got " +
                                    std::to_string(o.confidence));
      // Every item is read before anything is printed, so a bad one leaves
      // no half table behind.
      for (auto &g : o.groups)
        {
          if (g.sources.empty())
            throw std::invalid_argument("--group " + g.label + " has no runs");
          for (const auto &item : g.sources)
            if (!parse_numbers(item, g.values))
              g.values.push_back(read_run(item, o.quantity));
        }
      return o;
    }

    std::string fixed(double x, int digits)
    {
      std::ostringstream s;
      s << std::fixed << std::setprecision(digits) << x;
      return s.str();
    }

    std::string signed_fixed(double x, int digits)
    {
      return (x > 0 ? "+" : "") + fixed(x, digits);
    }

    std::string p_value(double p)
    {
      std::ostringstream s;
      if (p < 1e-4)
        s << std::scientific << std::setprecision(1) << p;
      else
        s << std::fixed << std::setprecision(p < 0.01 ? 4 : 3) << p;
      return s.str();
    }

    std::string report(const Options &o)
    {
      std::ostringstream md;
      const std::string  what = o.quantity == "max"    ? "maximum load"
                                : o.quantity == "held" ? "load held for the hold time"
                                                       : "mean of the load peaks";
      const int level = int(std::lround(100 * o.confidence));
      md << "Replicas: the " << what << " (kN) of each run\n\n"
         << "| group | runs | mean | sd | se | " << level << "% interval of the mean | min | max |"
         << (o.has_band ? " in " + fixed(o.band_low, 2) + "–" + fixed(o.band_high, 2) + " |" : "")
         << "\n|---|---|---|---|---|---|---|---|" << (o.has_band ? "---|" : "") << "\n";
      std::vector<analysis::SampleStatistics> stats;
      for (const auto &g : o.groups)
        {
          const auto s = analysis::statistics_of(g.values);
          stats.push_back(s);
          md << "| " << g.label << " | " << s.n << " | " << fixed(s.mean, 2) << " | ";
          if (s.n >= 2)
            {
              const auto i = analysis::mean_interval(s, o.confidence);
              md << fixed(s.standard_deviation, 2) << " | " << fixed(s.standard_error, 2) << " | "
                 << fixed(i.low, 2) << "–" << fixed(i.high, 2) << " (t " << fixed(i.t_quantile, 3)
                 << ")";
            }
          else
            md << "– | – | – (one run)";
          md << " | " << fixed(s.minimum, 2) << " | " << fixed(s.maximum, 2) << " |";
          if (o.has_band)
            {
              std::size_t inside = 0;
              for (double x : g.values)
                inside += (x >= o.band_low && x <= o.band_high);
              md << " " << inside << " of " << s.n << "; mean "
                 << (s.mean >= o.band_low && s.mean <= o.band_high ? "inside" : "outside") << " |";
            }
          md << "\n";
        }
      if (o.groups.size() >= 2)
        {
          md << "\nWelch's t test of each group against the one before (difference of the means, "
                "its standard error, t on the Welch-Satterthwaite degrees of freedom, two-sided "
                "p):\n\n| from | to | difference | change | se | t | dof | p |\n"
                "|---|---|---|---|---|---|---|---|\n";
          for (std::size_t k = 1; k < o.groups.size(); ++k)
            {
              md << "| " << o.groups[k - 1].label << " | " << o.groups[k].label << " | ";
              const auto &a = stats[k - 1], &b = stats[k];
              const double change = a.mean != 0 ? 100 * (b.mean - a.mean) / a.mean : 0;
              if (a.n >= 2 && b.n >= 2 && a.standard_error + b.standard_error > 0)
                {
                  const auto w = analysis::welch_test(a, b);
                  md << signed_fixed(w.difference, 2) << " | " << signed_fixed(change, 1)
                     << "% | " << fixed(w.standard_error, 2) << " | " << signed_fixed(w.t, 2)
                     << " | "
                     << fixed(w.degrees_of_freedom, 1) << " | " << p_value(w.p_two_sided)
                     << " |\n";
                }
              else
                md << signed_fixed(b.mean - a.mean, 2) << " | " << signed_fixed(change, 1)
                   << "% | – | – | – | – (a group of one run, or no spread) |\n";
            }
          std::vector<std::vector<double>> samples;
          for (const auto &g : o.groups)
            samples.push_back(g.values);
          try
            {
              const auto a = analysis::one_way_anova(samples);
              md << "\nOne-way analysis of variance over the " << o.groups.size()
                 << " groups: F = " << fixed(a.f, 3) << " on (" << a.df_between << ", "
                 << a.df_within << ") degrees of freedom, p = " << p_value(a.p)
                 << "; pooled standard deviation " << fixed(a.pooled_standard_deviation, 2)
                 << " kN.\n";
            }
          catch (const std::invalid_argument &e)
            {
              md << "\nNo analysis of variance: " << e.what() << ".\n";
            }
        }
      md << "\nRuns:\n\n";
      for (const auto &g : o.groups)
        {
          md << "- " << g.label << ":";
          for (double x : g.values)
            md << " " << fixed(x, 2);
          md << " (from";
          for (const auto &s : g.sources)
            md << " " << s;
          md << ")\n";
        }
      return md.str();
    }
  } // namespace

  int replicas_command(int argc, char **argv)
  {
    try
      {
        for (int k = 2; k < argc; ++k)
          if (std::string(argv[k]) == "--help" || std::string(argv[k]) == "-h")
            {
              std::cout << replicas_usage;
              return 0;
            }
        const Options     o    = parse(argc, argv);
        const std::string text = report(o);
        if (!o.out.empty())
          {
            std::ofstream file(o.out);
            if (!(file << text))
              throw std::invalid_argument("--out: cannot write " + o.out);
          }
        std::cout << text;
        return 0;
      }
    catch (const std::invalid_argument &e)
      {
        std::cerr << "floe: input error: " << e.what() << std::endl;
        return 2;
      }
  }
} // namespace floe::apps
