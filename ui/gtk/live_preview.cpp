#include "live_preview.hpp"

#include <libgimp/gimp.h>
#include <libgimp/gimpui.h>

#include "toolkit.hpp"

namespace fur::ui {
namespace {

// Room for the longest status the preview shows itself ("Quick preview, refining...").
constexpr int kStatusChars = 26;

}  // namespace

LivePreview::LivePreview(DrawableRef drawable, std::span<const fur::PreviewView> views, ReadPreviewSource read)
    : feed_(views, std::move(read),
            [link = link_] {
              // On the worker's thread: GLib's main loop runs the idle on the dialog's.
              g_idle_add_full(
                  G_PRIORITY_DEFAULT_IDLE,
                  [](gpointer data) -> gboolean {
                    if (LivePreview* preview = (*static_cast<std::shared_ptr<Link>*>(data))->preview)
                      preview->paint_delivered();
                    return G_SOURCE_REMOVE;
                  },
                  new std::shared_ptr<Link>(link),
                  [](gpointer data) { delete static_cast<std::shared_ptr<Link>*>(data); });
            }) {
  box_ = new_box(GTK_ORIENTATION_VERTICAL, 6);
  preview_ = new_aspect_preview(drawable);
  gtk_box_pack_start(GTK_BOX(box_), preview_, TRUE, TRUE, 0);

  GtkWidget* row = new_box(GTK_ORIENTATION_HORIZONTAL, 6);
  GtkWidget* label = gtk_label_new_with_mnemonic("_View:");
  GtkWidget* combo = gimp_int_combo_box_new(nullptr, 0, nullptr);
  for (std::size_t i = 0; i < feed_.views().size(); ++i)
    gimp_int_combo_box_append(GIMP_INT_COMBO_BOX(combo), GIMP_INT_STORE_VALUE, gint(i), GIMP_INT_STORE_LABEL,
                              view_label(feed_.views()[i]), -1);
  gimp_int_combo_box_set_active(GIMP_INT_COMBO_BOX(combo), 0);
  gtk_label_set_mnemonic_widget(GTK_LABEL(label), combo);
  gimp_help_set_help_data(combo, kViewTooltip, nullptr);
  // A status of fixed width (the full text in its tooltip): GTK 3 would
  // otherwise widen the dialog and re-allocate the preview whenever the text
  // grows, and GIMP paints a re-allocated preview black.
  status_ = gtk_label_new("");
  align_label(status_, 1.0);
  gtk_label_set_ellipsize(GTK_LABEL(status_), PANGO_ELLIPSIZE_END);
  gtk_label_set_width_chars(GTK_LABEL(status_), kStatusChars);
  gtk_label_set_max_width_chars(GTK_LABEL(status_), kStatusChars);
  gtk_box_pack_start(GTK_BOX(row), label, FALSE, FALSE, 0);
  gtk_box_pack_start(GTK_BOX(row), combo, FALSE, FALSE, 0);
  gtk_box_pack_start(GTK_BOX(row), status_, TRUE, TRUE, 0);
  gtk_box_pack_start(GTK_BOX(box_), row, FALSE, FALSE, 0);

  g_signal_connect(preview_, "invalidated", G_CALLBACK(invalidated), this);
  g_signal_connect(preview_, "notify::update", G_CALLBACK(update_toggled), this);
  g_signal_connect(combo, "changed", G_CALLBACK(view_chosen), this);
  gtk_widget_show_all(box_);
}

LivePreview::~LivePreview() {
  feed_.stop();  // cancels and joins: no frame arrives after this
  link_->preview = nullptr;
  if (photo_idle_) g_source_remove(photo_idle_);
}

void LivePreview::show(const fur::Settings& settings) {
  feed_.set_settings(settings);
  changed_ = true;
  request();
}

void LivePreview::reload() {
  feed_.reload();
  shown_ = {};
  changed_ = true;
  request();
}

void LivePreview::request() {
  if (!gimp_preview_get_update(GIMP_PREVIEW(preview_))) return;
  int width = 0, height = 0;
  gimp_preview_get_size(GIMP_PREVIEW(preview_), &width, &height);
  const std::optional<std::string> status = feed_.request(width, height);
  if (!status) return;
  if (width != asked_width_ || height != asked_height_) shown_ = {};  // a frame of another size
  changed_ = false;
  asked_width_ = width, asked_height_ = height;
  set_status(*status);
}

// GIMP emits "invalidated" (having painted the area black) when the preview
// is switched on and whenever it is re-allocated, which GTK 3 does for any
// change of the dialog's layout. Rendering again each time would cancel the
// render under way again and again; the shown frame is painted instead, as
// long as it is still what was asked for at this size.
void LivePreview::refresh() {
  int width = 0, height = 0;
  gimp_preview_get_size(GIMP_PREVIEW(preview_), &width, &height);
  if (changed_ || width != asked_width_ || height != asked_height_) return request();
  if (!gimp_preview_get_update(GIMP_PREVIEW(preview_)) || !shown_) return;
  paint(shown_);
  set_status(shown_status_);
}

void LivePreview::paint_delivered() {
  const std::optional<PreviewFeed::Delivery> delivered = feed_.take();
  if (!delivered) {
    shown_ = {};  // take() may have dropped the frame it pointed into
    return;
  }
  shown_ = delivered->picture;
  shown_status_ = delivered->status;
  if (!delivered->picture) return set_status(delivered->status);
  if (!gimp_preview_get_update(GIMP_PREVIEW(preview_))) return;
  paint(delivered->picture);
  set_status(delivered->status);
}

void LivePreview::paint(PreviewPicture picture) {
  if (!picture) return;
  GtkWidget* area = gimp_preview_get_area(GIMP_PREVIEW(preview_));
  gimp_preview_area_draw(GIMP_PREVIEW_AREA(area), 0, 0, picture.width, picture.height, GIMP_RGBA_IMAGE,
                         picture.first, picture.stride);
}

void LivePreview::set_status(const std::string& text) {
  gtk_label_set_text(GTK_LABEL(status_), text.c_str());
  gtk_widget_set_tooltip_text(status_, text.empty() ? nullptr : text.c_str());
}

void LivePreview::invalidated(GtkWidget*, LivePreview* preview) { preview->refresh(); }

void LivePreview::view_chosen(GtkWidget* combo, LivePreview* preview) {
  gint index = 0;
  if (!gimp_int_combo_box_get_active(GIMP_INT_COMBO_BOX(combo), &index)) return;
  preview->feed_.set_view(static_cast<std::size_t>(index));
  preview->changed_ = true;
  preview->request();
}

// With the preview off GIMP paints the area black; show the photo as it is
// instead, so that switching compares with and without fur.
void LivePreview::update_toggled(GObject*, GParamSpec*, LivePreview* preview) {
  if (gimp_preview_get_update(GIMP_PREVIEW(preview->preview_)) || preview->photo_idle_) return;
  preview->photo_idle_ = g_idle_add(
      [](gpointer data) -> gboolean {
        auto* p = static_cast<LivePreview*>(data);
        p->photo_idle_ = 0;
        p->paint(p->feed_.photo());
        p->set_status(kPreviewOffStatus);
        return G_SOURCE_REMOVE;
      },
      preview);
}

}  // namespace fur::ui
