#pragma once

#include "app/export/ExportSettings.h"

#include <QDialog>
#include <QString>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace twh::studio {

/// What File > Export Clip starts from: the take's length and frame rate, the range (the
/// timeline's selection, or the whole take), the 3D view's camera preset and layout, whether
/// models show ghost hands (the overlay layout needs one) and a suggested output file.
struct ClipExportDefaults {
  double duration = 0.0;
  double takeFps = 90.0;
  double from = 0.0;
  double to = 0.0;
  exporter::ExportLayout layout = exporter::ExportLayout::Single;
  render::CameraPreset camera = render::CameraPreset::Front;
  bool overlayModels = false;
  bool comparedModels = false; ///< some compared model has a result (the compare layouts)
  bool stabilised = false;     ///< the view's hand cameras turn with the wrist
  bool annotations = false;    ///< the take has annotation tiers to burn in
  QString output;
};

/// The export form: range, layout, camera, size, frame rate, codec, whether the annotation
/// labels under the playhead are burnt in, and the MP4 to write.
/// The range fields stay within the take; accepting an empty output or a range that does not
/// start before it ends is refused with the reason shown in the dialog. The export's own
/// checks (exporter::validateExport) run when it starts.
class ClipExportDialog : public QDialog {
  Q_OBJECT

public:
  explicit ClipExportDialog(const ClipExportDefaults& defaults, QWidget* parent = nullptr);

  /// The settings the form holds.
  exporter::ExportSettings settings() const;

public slots:
  void accept() override;

private:
  void browse();

  QDoubleSpinBox* from_ = nullptr;
  QDoubleSpinBox* to_ = nullptr;
  QComboBox* layout_ = nullptr;
  QComboBox* camera_ = nullptr;
  QComboBox* size_ = nullptr;
  QDoubleSpinBox* fps_ = nullptr;
  QComboBox* codec_ = nullptr;
  QCheckBox* annotations_ = nullptr;
  QCheckBox* stabilised_ = nullptr;
  QCheckBox* handsInset_ = nullptr;
  QLineEdit* output_ = nullptr;
  QLabel* message_ = nullptr;
};

} // namespace twh::studio
