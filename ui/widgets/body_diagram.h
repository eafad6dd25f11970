#pragma once
// A humanoid silhouette with one dot per humanoid type (the 21 of core/mapping/humanoid_bone_type.h), as
// Unity's Avatar and Godot's BoneMap editors draw them. The figure faces the viewer: the character's left
// is on the right. A dot's colour is the type's status in the MappingReview: green mapped, amber low
// confidence, red breaking a side or hierarchy rule, hollow grey missing; the selected joint's type is
// ringed. Clicking a dot with a bone selects that bone (CharacterDocument::setSelectedJoint); clicking a
// missing type pops up its ranked candidates (core/mapping/mapping_candidates.h) and picking one assigns
// the type as one undoable AssignBoneType. Hovering shows the type, the bone and what is wrong.

#include "core/mapping/humanoid_bone_type.h"

#include <QWidget>

#include <optional>

class QMenu;

namespace rigscope::ui {

class CharacterDocument;
class MappingReview;

class BodyDiagram final : public QWidget {
    Q_OBJECT
public:
    // `document` and `review` must outlive the widget.
    BodyDiagram(CharacterDocument& document, const MappingReview& review, QWidget* parent = nullptr);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

    // The centre of a type's dot in widget coordinates (for the current size).
    QPointF dotCenter(HumanoidBoneType type) const;
    // The type whose dot is under `position`, if any.
    std::optional<HumanoidBoneType> typeAt(const QPointF& position) const;
    // A menu (owned by the caller) with one action per ranked candidate bone for `type`, best first, or a
    // single disabled "no candidate" entry. Triggering an action assigns the type and selects the bone.
    QMenu* buildCandidateMenu(HumanoidBoneType type, QWidget* parent = nullptr);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    bool event(QEvent* event) override;

private:
    QRectF figureRect() const;
    QString toolTipFor(HumanoidBoneType type) const;

    CharacterDocument& m_document;
    const MappingReview& m_review;
};

} // namespace rigscope::ui
