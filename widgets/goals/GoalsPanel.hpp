#pragma once
/// @file
/// @brief The goals dock's panel: the cell's torch goals (from the seam sections or added at
/// the current TCP; renamed, reordered, deleted — each one undo step); the selected goal's
/// IK solutions (core solveGoal, collision-checked) to choose from, shown on the robot; the
/// jog sliders; unreachable or colliding goals and links coloured red, the reason reported.

#include <QWidget>
#include <map>
#include <memory>
#include <string>

#include "project/GoalReach.hpp"
#include "widgets/QtWidgetsFwd.hpp"

namespace weldcell::widgets {

class CellDocument;
class CellScene;
class CollisionCache;
class GoalHandle;
class JogPanel;
class Viewport;

class GoalsPanel : public QWidget {
  Q_OBJECT

 public:
  /// `scene` and `viewport` may be null (no 3D feedback, e.g. in tests of the list).
  GoalsPanel(CellDocument* doc, CellScene* scene, Viewport* viewport, QWidget* parent = nullptr);
  ~GoalsPanel() override;

  [[nodiscard]] QListWidget* list() const { return list_; }
  [[nodiscard]] QComboBox* solutions() const { return solutions_; }
  [[nodiscard]] JogPanel* jog() const { return jog_; }
  [[nodiscard]] GoalHandle* handle() const { return handle_.get(); }
  [[nodiscard]] QString statusText() const;
  /// @brief The reach of goal `index` (solved on demand, cached by pose).
  const project::GoalReach& reachOf(int index);

  void addFromSections();
  void addAtTcp();
  void moveSelected(int delta);
  void deleteSelected();
  void preferSelectedSolution();

 signals:
  /// @brief A message for the status bar (why a goal is unreachable, what collides).
  void statusMessage(const QString& text);

 private:
  void refreshList();
  void onSelectionChanged();
  void showSolution(int solution);
  void updateCollisions();
  void flagGoals();
  [[nodiscard]] int selectedGoal() const;
  [[nodiscard]] project::CollisionCheck collisionCheck();

  CellDocument* doc_;
  CellScene* scene_;
  Viewport* viewport_;
  std::unique_ptr<CollisionCache> collisions_;
  std::unique_ptr<GoalHandle> handle_;
  QListWidget* list_;
  QPushButton* fromSections_;
  QPushButton* addAtTcp_;
  QPushButton* up_;
  QPushButton* down_;
  QPushButton* delete_;
  QComboBox* solutions_;
  QPushButton* prefer_;
  QLabel* status_;
  JogPanel* jog_;
  struct CachedReach {
    std::string key;
    project::GoalReach reach;
  };
  std::map<int, CachedReach> reach_;
  const void* reachWorld_ = nullptr;
};

}  // namespace weldcell::widgets
