#include "cli/model_options.hpp"

#include <cmath>

namespace malt::cli {

void ModelOptions::add_to(CLI::App& cmd, const std::string& group) {
  entries_.clear();
  entries_.reserve(fields::input_fields().size());  // the options keep pointers into the entries
  for (const fields::InputField& f : fields::input_fields()) {
    entries_.push_back(Entry{&f, "", nullptr});
    Entry& e = entries_.back();
    std::string help = f.what;
    if (*f.unit != '\0') help += std::string(" [") + f.unit + "]";
    if (f.field == Field::shape) {
      std::string names;
      for (const std::string& n : fields::choice_names(f.field)) names += (names.empty() ? "" : ", ") + n;
      help += ": " + names;
    }
    std::string names = std::string("--") + f.key;
    if (f.field == Field::accuracy) names += ",--accuracy";  // the name it had before the field options
    static const char* kTypeNames[] = {"NUMBER", "INT", "NAME", "BOOL"};
    e.option = cmd.add_option(names, e.text, help)->group(group)->type_name(kTypeNames[static_cast<int>(f.kind)]);
  }
}

bool ModelOptions::given(Field field) const {
  const CLI::Option* o = option(field);
  return o != nullptr && o->count() > 0;
}

std::vector<std::string> ModelOptions::given_keys() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_)
    if (e.option->count() > 0) out.emplace_back(e.field->key);
  return out;
}

CLI::Option* ModelOptions::option(Field field) const {
  for (const Entry& e : entries_)
    if (e.field->field == field && field != Field::none) return e.option;
  return nullptr;
}

bool ModelOptions::apply(Soil& soil, Intruder& intruder, Options& options, std::string& error) const {
  for (const Entry& e : entries_) {
    if (e.option->count() == 0) continue;
    const fields::InputField& f = *e.field;
    const std::string name = std::string("--") + f.key;
    switch (f.kind) {
      case fields::Kind::real: {
        double v = 0;
        if (!parse_number(e.text, v)) {
          error = name + " = \"" + e.text + "\" must be a number";
          return false;
        }
        fields::set_user_value(f.field, v, soil, intruder);
        break;
      }
      case fields::Kind::count: {
        double v = 0;
        if (!parse_number(e.text, v) || v != std::floor(v)) {
          error = name + " = \"" + e.text + "\" must be a whole number";
          return false;
        }
        if (!(v >= 0 && v <= 65535)) {  // does not fit the field: refuse it as the model would
          error = fields::rejection({Status::out_of_range, f.field}, soil, intruder, options, name, e.text);
          return false;
        }
        intruder.tooth_count = static_cast<std::uint16_t>(v);
        break;
      }
      case fields::Kind::choice:
        if (!fields::set_choice(f.field, e.text, intruder, options)) {
          error = name + " " + fields::allowed(f.field, soil, intruder, options) + " (got \"" + e.text + "\")";
          return false;
        }
        break;
      case fields::Kind::flag:
        if (e.text != "true" && e.text != "false") {
          error = name + " must be true or false (got \"" + e.text + "\")";
          return false;
        }
        options.interface_friction = e.text == "true";
        break;
    }
  }
  return true;
}

}  // namespace malt::cli
