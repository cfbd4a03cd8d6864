// offboard/task/term_builder.cpp — names on the model to ids, with the file's line.
#include "offboard/task/term_builder.h"

namespace hrp2::task {

cost::Norm TermBuilder::norm() const {
  cost::Norm n;
  n.kind = t_.norm.type;
  n.p = t_.norm.p;
  return n;
}

Error TermBuilder::error(const std::string& field, const std::string& what) const {
  return t_.at(field).error("term '" + t_.name + "', field '" + field + "'", what);
}

Expected<int> TermBuilder::site(const std::string& name, const std::string& field) const {
  const int id = mj_name2id(m_, mjOBJ_SITE, name.c_str());
  if (id < 0) return error(field, "no site named '" + name + "' in the model");
  return id;
}

Expected<int> TermBuilder::body(const std::string& name, const std::string& field) const {
  const int id = mj_name2id(m_, mjOBJ_BODY, name.c_str());
  if (id < 0) return error(field, "no body named '" + name + "' in the model");
  return id;
}

Expected<std::vector<int>> TermBuilder::joints() const {
  std::vector<int> ids;
  if (t_.joints.empty()) {
    for (int j = 0; j < m_->njnt; ++j)
      if (m_->jnt_type[j] == mjJNT_HINGE || m_->jnt_type[j] == mjJNT_SLIDE) ids.push_back(j);
    return ids;
  }
  for (const auto& n : t_.joints) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, n.c_str());
    if (j < 0) return error("joints", "no joint named '" + n + "' in the model");
    if (m_->jnt_type[j] != mjJNT_HINGE && m_->jnt_type[j] != mjJNT_SLIDE)
      return error("joints", "joint '" + n + "' is not a hinge or slide");
    ids.push_back(j);
  }
  return ids;
}

Expected<TermBuilder::Limb> TermBuilder::limb(const std::string& name, const std::string& field) const {
  const int i = task_ == nullptr ? -1 : task_->contactIndex(name);
  if (i < 0) {
    std::string list;
    if (task_ != nullptr)
      for (const auto& c : task_->contacts) list += (list.empty() ? "" : ", ") + c.name;
    return error(field, "no contact named '" + name + "' in the task's contacts (" + (list.empty() ? "none" : list) + ")");
  }
  auto s = site(task_->contacts[static_cast<std::size_t>(i)].site, field);
  if (!s) return s.error();
  return Limb{i, *s};
}

}  // namespace hrp2::task
