// SPDX-License-Identifier: MIT
#include "core/dataset.h"

#include <algorithm>

namespace graspkit {

std::string Sample::Stem() const { return std::filesystem::path(image_path).stem().string(); }

const Category* Dataset::FindCategory(int id) const {
  for (const Category& c : categories)
    if (c.id == id) return &c;
  return nullptr;
}

const Category* Dataset::FindCategory(const std::string& name) const {
  for (const Category& c : categories)
    if (c.name == name) return &c;
  return nullptr;
}

int Dataset::AddCategory(const std::string& name) {
  if (const Category* c = FindCategory(name)) return c->id;
  int next = 1;
  for (const Category& c : categories) next = std::max(next, c.id + 1);
  categories.push_back(Category{next, name, {}, {}});
  return next;
}

std::string Dataset::CategoryName(int id) const {
  const Category* c = FindCategory(id);
  return c ? c->name : std::string("#").append(std::to_string(id));
}

size_t Dataset::ObjectCount() const {
  size_t n = 0;
  for (const Sample& s : samples) n += s.objects.size();
  return n;
}

}  // namespace graspkit
