#include "ui/panels/bone_mapping_panel.h"

#include "ui/commands/remap_bones.h"
#include "ui/delegates/bone_type_delegate.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/findings_model.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListView>
#include <QSplitter>
#include <QAction>
#include <QPushButton>
#include <QTreeView>
#include <QVBoxLayout>

namespace rigscope::ui {

BoneMappingPanel::BoneMappingPanel(CharacterDocument& document, QWidget* parent) : QWidget(parent), m_document(document)
{
    m_model = new BoneMappingModel(document, this);
    m_findingsModel = new FindingsModel(document, this);

    m_tree = new QTreeView(this);
    m_tree->setModel(m_model);
    m_tree->setItemDelegateForColumn(BoneMappingModel::TypeColumn, new BoneTypeDelegate(m_tree));
    m_tree->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::SelectedClicked |
                            QAbstractItemView::EditKeyPressed);
    m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
    m_tree->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_tree->setUniformRowHeights(true);
    m_tree->setIndentation(10); // rigs nest 10-20 levels deep: keep the names readable
    m_tree->header()->setStretchLastSection(false);
    m_tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_tree->header()->setSectionResizeMode(BoneMappingModel::NameColumn, QHeaderView::Stretch);
    m_tree->setMinimumWidth(360);

    m_algorithm = new QComboBox(this);
    m_algorithm->addItem(tr("smart"), int(MappingAlgorithm::Smart));
    m_algorithm->addItem(tr("meep (seed-compatible)"), int(MappingAlgorithm::Meep));
    m_algorithm->setToolTip(tr("Changing the algorithm re-maps the bones; bones set by hand keep their type."));
    m_buttons = new QHBoxLayout;

    m_missing = new QLabel(this);
    m_missing->setWordWrap(true);
    m_missing->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_findings = new QListView(this);
    m_findings->setModel(m_findingsModel);
    m_findings->setWordWrap(true);
    m_findings->setEditTriggers(QAbstractItemView::NoEditTriggers);

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Algorithm:"), this));
    top->addWidget(m_algorithm, 1);
    auto* findingsBox = new QWidget(this);
    auto* findingsLayout = new QVBoxLayout(findingsBox);
    findingsLayout->setContentsMargins(0, 0, 0, 0);
    findingsLayout->addWidget(m_missing);
    findingsLayout->addWidget(new QLabel(tr("Findings:"), findingsBox));
    findingsLayout->addWidget(m_findings);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(m_tree);
    splitter->addWidget(findingsBox);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addLayout(m_buttons);
    layout->addWidget(splitter, 1);

    connect(m_algorithm, &QComboBox::activated, this, [this] {
        const auto algorithm = static_cast<MappingAlgorithm>(m_algorithm->currentData().toInt());
        if (!m_document.hasCharacter() || algorithm == m_document.mapping().algorithm)
            return;
        m_document.undoStack()->push(new RemapBones(m_document, algorithm));
    });
    connect(
        m_tree->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
        [this](const QModelIndex& current) { m_document.setSelectedJoint(BoneMappingModel::jointOfIndex(current)); });
    connect(&m_document, &CharacterDocument::selectedJointChanged, this, &BoneMappingPanel::selectJointInTree);
    connect(&m_document, &CharacterDocument::characterChanged, this, [this] {
        syncFromDocument();
        m_tree->expandAll();
    });
    connect(&m_document, &CharacterDocument::mappingReset, this, &BoneMappingPanel::syncFromDocument);
    connect(&m_document, &CharacterDocument::assignmentChanged, this, &BoneMappingPanel::updateMissing);
    syncFromDocument();
    m_tree->expandAll();
}

void BoneMappingPanel::addActionButton(QAction* action, const QString& shortText)
{
    auto* button = new QPushButton(shortText, this);
    button->setToolTip(action->text().remove(QLatin1Char('&')));
    button->setEnabled(action->isEnabled());
    connect(button, &QPushButton::clicked, action, &QAction::trigger);
    connect(action, &QAction::changed, button, [button, action] { button->setEnabled(action->isEnabled()); });
    m_buttons->addWidget(button);
}

void BoneMappingPanel::syncFromDocument()
{
    const int found = m_algorithm->findData(int(m_document.mapping().algorithm));
    m_algorithm->setCurrentIndex(found < 0 ? 0 : found);
    m_algorithm->setEnabled(m_document.jointCount() > 0);
    updateMissing();
}

void BoneMappingPanel::updateMissing()
{
    if (m_document.jointCount() == 0) {
        m_missing->setText(m_document.hasCharacter() ? tr("This character has no skin to map.") : QString());
        return;
    }
    QStringList names;
    for (HumanoidBoneType type : m_document.mapping().missingTypes())
        names << QString::fromLatin1(toString(type).data(), qsizetype(toString(type).size()));
    m_missing->setText(names.isEmpty()
                           ? tr("All 21 types are mapped.")
                           : tr("Missing (%1): %2").arg(names.size()).arg(names.join(QStringLiteral(", "))));
}

void BoneMappingPanel::selectJointInTree(int joint)
{
    const QModelIndex index = m_model->indexOfJoint(joint);
    if (index == m_tree->currentIndex())
        return;
    if (!index.isValid()) {
        m_tree->selectionModel()->clearSelection();
        m_tree->selectionModel()->setCurrentIndex(QModelIndex(), QItemSelectionModel::NoUpdate);
        return;
    }
    m_tree->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    m_tree->scrollTo(index);
}

} // namespace rigscope::ui
