#pragma once
// The influences of one vertex as a table: joint (name and index), weight, the vertex in
// the joint's bind frame (local xyz) and its contribution w * (p_j + q_j * local) to the
// deformed position at the current pose. Padding slots (weight 0) are left out.

#include <QAbstractTableModel>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "core/character.h"
#include "core/pose.h"

namespace ui {

class VertexInfluenceModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { JointColumn, WeightColumn, LocalColumn, ContributionColumn, ColumnCount };
    enum Role { JointRole = Qt::UserRole + 1 };

    explicit VertexInfluenceModel(QObject* parent = nullptr);

    // Shows `vertex` of `character` (nullptr or -1: empty) at `pose`.
    void setVertex(std::shared_ptr<const core::Character> character, int vertex,
                   const core::Pose& pose);
    // Recomputes the contributions for a new pose (same vertex).
    void setPose(const core::Pose& pose);
    int vertex() const { return m_vertex; }
    // Sum of the contributions: the seed linear blend position of the vertex.
    glm::vec3 blendedPosition() const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    struct Row {
        core::Influence influence;
        glm::vec3 contribution{0.0f};
    };
    void computeContributions(const core::Pose& pose);

    std::shared_ptr<const core::Character> m_character;
    int m_vertex = -1;
    std::vector<Row> m_rows;
};

}  // namespace ui
