// The xacro expander (xacro.h) over tinyxml2: the input tree walked once, macros and includes expanded in place.
#include "description_readers.h"
#include "pinch/describe/xacro.h"

#include <tinyxml2.h>

#include <filesystem>
#include <list>
#include <memory>
#include <optional>
#include <vector>

#include "pinch/core/error.h"
#include "xacro_expression.h"

namespace pinch::describe {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

std::string resolve_uri(const std::string& uri, const PackageMap& packages, const std::string& base_dir, const std::string& file) {
  // the longest key that is the URI's first path components: a map can name a package or a folder inside one
  auto from_package = [&](const std::string& rest) {
    const PackageMap::value_type* best = nullptr;
    for (const auto& kv : packages)
      if ((rest == kv.first || rest.rfind(kv.first + "/", 0) == 0) && (!best || kv.first.size() > best->first.size())) best = &kv;
    if (!best) {
      const std::string pkg = rest.substr(0, rest.find('/'));
      throw core::InputError(file, uri, "package '" + pkg + "' is not in the package map (give its folder: --package " + pkg + "=DIR)");
    }
    const std::string tail = rest.size() > best->first.size() ? rest.substr(best->first.size() + 1) : "";
    return (fs::path(best->second) / tail).lexically_normal().string();
  };
  if (uri.rfind("package://", 0) == 0) return from_package(uri.substr(10));
  if (uri.rfind("model://", 0) == 0) return from_package(uri.substr(8));
  if (uri.rfind("file://", 0) == 0) return uri.substr(7);
  if (fs::path(uri).is_absolute()) return uri;
  return (fs::path(base_dir) / uri).lexically_normal().string();
}

namespace {

constexpr int kMaxDepth = 64;  // nested macro calls and includes: deeper is a macro or include calling itself
// elements written at most: a macro that calls another twice, nested, doubles the output with each level
constexpr int kMaxElements = 200000;

struct Macro {
  struct Param {
    std::string name;
    std::optional<std::string> fallback;  // the default's text
    int block = 0;                        // 1: *name (an element), 2: **name (the elements inside one)
  };
  std::vector<Param> params;
  const XMLElement* body = nullptr;
  std::string file;
};

struct Scope {
  std::map<std::string, XacroValue> values;
  std::map<std::string, std::vector<const XMLElement*>> blocks;
  Scope* parent = nullptr;
  std::optional<XacroValue> find(const std::string& name) const {
    for (const Scope* s = this; s; s = s->parent)
      if (auto it = s->values.find(name); it != s->values.end()) return it->second;
    return std::nullopt;
  }
  const std::vector<const XMLElement*>* block(const std::string& name) const {
    for (const Scope* s = this; s; s = s->parent)
      if (auto it = s->blocks.find(name); it != s->blocks.end()) return &it->second;
    return nullptr;
  }
};

class Expander {
 public:
  Expander(const PackageMap& packages, const std::map<std::string, std::string>& args) : packages_(packages), args_(args) {}

  std::string run(const std::string& path) {
    const XMLDocument& doc = load(path, path);
    const XMLElement* root = doc.RootElement();
    if (!root) throw core::InputError(path, "", "no root element");
    XMLElement* out_root = out_.NewElement(root->Name());
    out_.InsertEndChild(out_.NewDeclaration());
    out_.InsertEndChild(out_root);
    Scope global;
    for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a; a = a->Next())
      if (std::string(a->Name()).rfind("xmlns", 0) != 0) out_root->SetAttribute(a->Name(), substitute(a->Value(), global, path).c_str());
    expand_children(root, out_root, global, path, 0);
    tinyxml2::XMLPrinter printer;
    out_.Print(&printer);
    return printer.CStr();
  }

 private:
  const PackageMap& packages_;
  std::map<std::string, std::string> args_;
  std::list<std::unique_ptr<XMLDocument>> docs_;  // every file read: macros point into them
  std::map<std::string, Macro> macros_;
  XMLDocument out_;
  int elements_ = 0;
  std::size_t text_bytes_ = 0;  // written by every substitution so far

  const XMLDocument& load(const std::string& path, const std::string& from) {
    auto doc = std::make_unique<XMLDocument>();
    if (!is_file(path)) throw core::InputError(from, path, "no such file");
    if (doc->LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
      throw core::InputError(path, "line " + std::to_string(doc->ErrorLineNum()), std::string("not XML: ") + doc->ErrorStr());
    docs_.push_back(std::move(doc));
    return *docs_.back();
  }

  // ${expr}, $(find pkg), $(arg name) in a text
  std::string substitute(const std::string& text, const Scope& scope, const std::string& file) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
      if (text_bytes_ + out.size() > kMaxXacroTextBytes)
        throw core::InputError(file, text.substr(0, 60), "expands to more than " + std::to_string(kMaxXacroTextBytes >> 20) +
                                                             " MiB of text (properties that multiply without end?)");
      if (text[i] != '$' || i + 1 >= text.size() || (text[i + 1] != '{' && text[i + 1] != '(')) {
        out += text[i++];
        continue;
      }
      const char close = text[i + 1] == '{' ? '}' : ')';
      const std::size_t end = text.find(close, i + 2);
      if (end == std::string::npos) throw core::InputError(file, text, "unterminated $" + std::string(1, text[i + 1]));
      const std::string inner = text.substr(i + 2, end - i - 2);
      if (close == '}') {
        try {
          out += evaluate_xacro_expression(inner, [&](const std::string& n) { return scope.find(n); }).str();
        } catch (const std::runtime_error& e) {
          throw core::InputError(file, text, e.what());
        }
      } else {
        const std::size_t space = inner.find(' ');
        const std::string verb = inner.substr(0, space), arg = space == std::string::npos ? "" : inner.substr(space + 1);
        if (verb == "find") {
          out += resolve_uri("package://" + arg, packages_, ".", file);
        } else if (verb == "arg") {
          const auto it = args_.find(arg);
          if (it == args_.end()) throw core::InputError(file, text, "no value for xacro:arg '" + arg + "'");
          out += it->second;
        } else {
          throw core::InputError(file, text, "$(" + verb + " ...) is not supported (find and arg are)");
        }
      }
      i = end + 1;
    }
    text_bytes_ += out.size();
    if (text_bytes_ > kMaxXacroTextBytes)
      throw core::InputError(file, text.substr(0, 60), "expands to more than " + std::to_string(kMaxXacroTextBytes >> 20) +
                                                           " MiB of text (properties that multiply without end?)");
    return out;
  }

  std::string attribute(const XMLElement* e, const char* name, const std::string& file, bool required = true) {
    const char* v = e->Attribute(name);
    if (!v && required)
      throw core::InputError(file, std::string(e->Name()) + " (line " + std::to_string(e->GetLineNum()) + ")", std::string("needs the attribute ") + name);
    return v ? v : "";
  }

  void expand_children(const XMLElement* in, XMLNode* out, Scope& scope, const std::string& file, int depth) {
    for (const XMLNode* n = in->FirstChild(); n; n = n->NextSibling()) {
      if (const XMLElement* e = n->ToElement()) expand_element(e, out, scope, file, depth);
      else if (const tinyxml2::XMLText* t = n->ToText()) out->InsertEndChild(out_.NewText(substitute(t->Value(), scope, file).c_str()));
    }
  }

  // a macro's params attribute: names, *block and **block parameters, name:=default with ^| and ^ taken as defaults
  static std::vector<Macro::Param> macro_params(const std::string& params) {
    std::vector<Macro::Param> out;
    for (std::size_t i = 0; i < params.size();) {
      while (i < params.size() && std::isspace(static_cast<unsigned char>(params[i]))) ++i;
      if (i >= params.size()) break;
      std::size_t j = i;
      char quote = 0;
      while (j < params.size() && (quote || !std::isspace(static_cast<unsigned char>(params[j])))) {
        if (params[j] == '\'' || params[j] == '"') quote = quote == params[j] ? 0 : quote ? quote : params[j];
        ++j;
      }
      std::string token = params.substr(i, j - i);
      i = j;
      Macro::Param p;
      while (!token.empty() && token[0] == '*') ++p.block, token.erase(0, 1);
      const std::size_t eq = token.find(":=");
      p.name = token.substr(0, eq);
      if (eq != std::string::npos) {
        std::string d = token.substr(eq + 2);
        if (d.size() >= 2 && (d[0] == '\'' || d[0] == '"') && d.back() == d[0]) d = d.substr(1, d.size() - 2);
        if (d.rfind("^|", 0) == 0) d = d.substr(2);  // "use the outer value, else this": taken as the default
        else if (d == "^") d.clear();
        p.fallback = d;
      }
      out.push_back(p);
    }
    return out;
  }

  // xacro:property: a value, a default (kept if the name is set already), or a block of elements
  void define_property(const XMLElement* e, Scope& scope, const std::string& file) {
    const std::string key = attribute(e, "name", file);
    if (const char* v = e->Attribute("value")) scope.values[key] = xacro_literal(substitute(v, scope, file));
    else if (const char* d = e->Attribute("default")) {
      if (!scope.find(key)) scope.values[key] = xacro_literal(substitute(d, scope, file));
    } else {
      std::vector<const XMLElement*>& block = scope.blocks[key];  // a block property: the elements inside
      block.clear();
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) block.push_back(c);
    }
  }

  // a macro called: its parameters bound in a scope of their own (values, blocks, defaults), then its body expanded
  void call_macro(const XMLElement* e, const Macro& m, XMLNode* out, Scope& scope, const std::string& file, const std::string& where,
                  int depth) {
    const std::string verb = std::string(e->Name()).substr(6);
    Scope inner;
    inner.parent = &scope;
    std::vector<const XMLElement*> given;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) given.push_back(c);
    std::size_t next_block = 0;
    for (const Macro::Param& p : m.params) {
      if (p.block == 1) {
        if (next_block >= given.size()) throw core::InputError(file, where, "macro '" + verb + "' needs the block *" + p.name);
        inner.blocks[p.name] = {given[next_block++]};
      } else if (p.block == 2) {
        if (next_block >= given.size()) throw core::InputError(file, where, "macro '" + verb + "' needs the block **" + p.name);
        std::vector<const XMLElement*>& b = inner.blocks[p.name];
        for (const XMLElement* c = given[next_block++]->FirstChildElement(); c; c = c->NextSiblingElement()) b.push_back(c);
      } else if (const char* v = e->Attribute(p.name.c_str())) {
        inner.values[p.name] = xacro_literal(substitute(v, scope, file));
      } else if (p.fallback) {
        inner.values[p.name] = xacro_literal(substitute(*p.fallback, inner, m.file));
      } else {
        throw core::InputError(file, where, "macro '" + verb + "' needs the parameter " + p.name);
      }
    }
    expand_children(m.body, out, inner, m.file, depth + 1);
  }

  void expand_element(const XMLElement* e, XMLNode* out, Scope& scope, const std::string& file, int depth) {
    if (depth > kMaxDepth) throw core::InputError(file, e->Name(), "nested more than " + std::to_string(kMaxDepth) + " deep: a macro or include that calls itself");
    const std::string name = e->Name();
    const std::string where = name + " (line " + std::to_string(e->GetLineNum()) + ")";
    if (name.rfind("xacro:", 0) != 0) {
      if (++elements_ > kMaxElements)
        throw core::InputError(file, where, "expands to more than " + std::to_string(kMaxElements) + " elements (macros that multiply without end?)");
      XMLElement* copy = out_.NewElement(e->Name());
      for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
        copy->SetAttribute(a->Name(), substitute(a->Value(), scope, file).c_str());
      out->InsertEndChild(copy);
      expand_children(e, copy, scope, file, depth);
      return;
    }
    const std::string verb = name.substr(6);
    if (verb == "property") {
      define_property(e, scope, file);
    } else if (verb == "arg") {
      const std::string key = attribute(e, "name", file);
      if (!args_.count(key) && e->Attribute("default")) args_[key] = substitute(e->Attribute("default"), scope, file);
    } else if (verb == "macro") {
      Macro m;
      m.body = e;
      m.file = file;
      m.params = macro_params(attribute(e, "params", file, false));
      macros_[attribute(e, "name", file)] = m;
    } else if (verb == "include") {
      const std::string target = resolve_uri(substitute(attribute(e, "filename", file), scope, file), packages_,
                                             fs::path(file).parent_path().string(), file);
      const XMLDocument& doc = load(target, file);
      if (const XMLElement* root = doc.RootElement()) expand_children(root, out, scope, target, depth + 1);
    } else if (verb == "if" || verb == "unless") {
      const std::string value = substitute(attribute(e, "value", file), scope, file);
      if (xacro_literal(value).truthy() == (verb == "if")) expand_children(e, out, scope, file, depth + 1);
    } else if (verb == "insert_block") {
      const std::string key = attribute(e, "name", file);
      const auto* block = scope.block(key);
      if (!block) throw core::InputError(file, where, "no block '" + key + "'");
      for (const XMLElement* b : *block) expand_element(b, out, scope, file, depth + 1);
    } else if (auto it = macros_.find(verb); it != macros_.end()) {
      call_macro(e, it->second, out, scope, file, where, depth);
    } else {
      throw core::InputError(file, where, "no macro or xacro element '" + verb + "'");
    }
  }
};

}  // namespace

std::string expand_xacro(const std::string& path, const PackageMap& packages, const std::map<std::string, std::string>& args) {
  return Expander(packages, args).run(path);
}

}  // namespace pinch::describe
