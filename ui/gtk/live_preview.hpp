#pragma once
// The dialog's live preview (GTK 2 or 3): GIMP's aspect preview of the drawable
// (the whole layer, scaled to fit, since the fur is a render of the whole
// object and grows past the selection), painted with the frames of a
// PreviewFeed. A change of a setting asks for a frame at once. A menu
// switches the view (fur, the recovered relief, the strand directions).

#include <libgimp/gimp.h>
#include <gtk/gtk.h>

#include <memory>
#include <span>
#include <string>

#include "preview_feed.hpp"
#include "toolkit.hpp"

namespace fur::ui {

class LivePreview {
 public:
  // `views`: the views the menu offers, the first shown first.
  LivePreview(DrawableRef drawable, std::span<const fur::PreviewView> views, ReadPreviewSource read);
  ~LivePreview();
  LivePreview(const LivePreview&) = delete;
  LivePreview& operator=(const LivePreview&) = delete;

  GtkWidget* widget() const { return box_; }

  // Renders `settings` (the last ones asked for are kept for a change of view).
  void show(const fur::Settings& settings);
  // The inputs changed (another map): reads them again, then renders.
  void reload();

 private:
  void request();
  void refresh();
  void paint_delivered();
  void paint(PreviewPicture picture);
  void set_status(const std::string& text);

  static void invalidated(GtkWidget*, LivePreview* preview);
  static void view_chosen(GtkWidget* combo, LivePreview* preview);
  static void update_toggled(GObject*, GParamSpec*, LivePreview* preview);

  // What the main loop's idle calls that paint a delivered frame reach: the
  // preview, or nothing once it is gone (they may still be queued then).
  struct Link {
    LivePreview* preview;
  };
  std::shared_ptr<Link> link_ = std::make_shared<Link>(Link{this});
  PreviewFeed feed_;  // after link_, which its worker uses
  GtkWidget* box_ = nullptr;
  GtkWidget* preview_ = nullptr;
  GtkWidget* status_ = nullptr;
  guint photo_idle_ = 0;  // the photo waiting to be painted after GIMP's own "preview off"

  // What was last asked for and shown, so that GIMP's "invalidated" after a
  // mere resize paints the frame again instead of rendering it again.
  bool changed_ = true;  // settings, view or inputs changed since the last request
  int asked_width_ = 0, asked_height_ = 0;
  PreviewPicture shown_;  // the newest frame taken (valid until the next take or reload)
  std::string shown_status_;
};

}  // namespace fur::ui
