// A flat JSON object for --json output: numbers, strings, nested objects.
#pragma once

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace floe::simulation
{
  class JsonObject
  {
  public:
    JsonObject &add(const std::string &key, double v)
    {
      std::ostringstream s;
      if (std::isfinite(v))
        s << std::setprecision(10) << v;
      else
        s << "null";
      items_.emplace_back(key, s.str());
      return *this;
    }
    /// Not an overload of add: add(key, bool) beside add(key, double) would
    /// make every call with an integer value ambiguous.
    JsonObject &add_bool(const std::string &key, bool v)
    {
      items_.emplace_back(key, v ? "true" : "false");
      return *this;
    }
    JsonObject &add(const std::string &key, const std::string &v)
    {
      items_.emplace_back(key, quote(v));
      return *this;
    }
    JsonObject &add(const std::string &key, const char *v) { return add(key, std::string(v)); }
    JsonObject &add(const std::string &key, const JsonObject &o)
    {
      items_.emplace_back(key, o.str());
      return *this;
    }
    JsonObject &add(const std::string &key, const std::vector<std::string> &list)
    {
      std::string s = "[";
      for (std::size_t k = 0; k < list.size(); ++k)
        s += (k ? ", " : "") + quote(list[k]);
      items_.emplace_back(key, s + "]");
      return *this;
    }
    std::string str() const
    {
      std::string s = "{";
      for (std::size_t k = 0; k < items_.size(); ++k)
        s += (k ? ", " : "") + quote(items_[k].first) + ": " + items_[k].second;
      return s + "}";
    }

  private:
    static std::string quote(const std::string &v)
    {
      std::string s = "\"";
      for (char c : v)
        {
          if (c == '"' || c == '\\')
            s += '\\';
          if (c == '\n')
            {
              s += "\\n";
              continue;
            }
          s += c;
        }
      return s + "\"";
    }
    std::vector<std::pair<std::string, std::string>> items_;
  };
} // namespace floe::simulation
