#pragma once
/// @file
/// @brief Forward declarations of the Qt form widgets that panel headers keep pointers to, so
/// that each panel header does not repeat the list (their .cpp files include the classes).

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSlider;
class QSpinBox;
class QTableWidget;
class QToolButton;
