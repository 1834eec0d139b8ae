#pragma once
// A minimal JSON writer for reports (objects, arrays, numbers, strings, booleans); non-finite numbers become null.
#include <string>
#include <vector>

namespace nlgran {

class JsonWriter {
 public:
  JsonWriter& begin_object(const std::string& key = "");
  JsonWriter& end_object();
  /// An array of objects or values: inside it, pass an empty key (begin_object(), value("", v)).
  JsonWriter& begin_array(const std::string& key = "");
  JsonWriter& end_array();
  JsonWriter& value(const std::string& key, double v);
  JsonWriter& value(const std::string& key, const std::string& v);
  JsonWriter& value(const std::string& key, long long v);
  JsonWriter& flag(const std::string& key, bool v);  ///< true | false
  JsonWriter& array(const std::string& key, const std::vector<double>& v);
  std::string str() const { return out_ + "\n"; }

 private:
  void key(const std::string& k);
  JsonWriter& close(char bracket);
  static std::string quote(const std::string& s);
  static std::string number(double v);
  std::string out_;
  std::vector<bool> first_{};
  int depth_ = 0;
};

}  // namespace nlgran
