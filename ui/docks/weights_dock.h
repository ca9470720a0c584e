#pragma once
// Skin weights: the display mode (shaded, wireframe, single-joint heatmap, dominant joint,
// influence count, weight-sum error), the heatmap's joint, a colour legend with values,
// and the picked vertex: its influences (joint, weight, local coordinates, contribution)
// and its bind and deformed positions.

#include <QDockWidget>
#include <QPointer>
#include <vector>

class QComboBox;
class QFormLayout;
class QLabel;
class QScrollArea;
class QTableView;

namespace ui {

class ColorLegend;
class Session;
class VertexInfluenceModel;

class WeightsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit WeightsDock(QWidget* parent = nullptr);

    void setSession(Session* session);
    QComboBox* modeCombo() const { return m_mode; }
    QComboBox* jointCombo() const { return m_joint; }
    ColorLegend* legend() const { return m_legend; }
    QTableView* influenceTable() const { return m_table; }
    VertexInfluenceModel* influenceModel() const { return m_influences; }
    QString vertexSummary() const;  // the picked vertex's title and positions, for tests

private:
    QWidget* createDisplayGroup();
    QWidget* createVertexGroup();
    void onCharacterChanged();
    void onModeChanged();
    void onHeatmapJointChanged();
    void onVertexChanged();
    void onPoseChanged();
    void updateLegend();
    void updateVertexPositions();

    QPointer<Session> m_session;
    QFormLayout* m_displayForm = nullptr;
    QComboBox* m_mode = nullptr;
    QComboBox* m_joint = nullptr;
    ColorLegend* m_legend = nullptr;
    QScrollArea* m_legendScroll = nullptr;  // the legend, scrolling past kLegendMaxHeight
    QLabel* m_legendNote = nullptr;
    QLabel* m_vertexTitle = nullptr;
    QLabel* m_vertexBind = nullptr;
    QLabel* m_vertexDeformed = nullptr;
    QLabel* m_vertexBlend = nullptr;
    QTableView* m_table = nullptr;
    VertexInfluenceModel* m_influences = nullptr;
    std::vector<int> m_dominantCounts;  // per joint: vertices it dominates
};

}  // namespace ui
