/*
 * knn_inspect.h -- an extension of the knn_learner plugin: what its memory
 * holds and which inputs its distance uses. A plugin's own extension is a C
 * struct under an id in the plugin author's domain; a caller asks for it with
 * tx_object -> get_extension(instance, KNN_INSPECT_EXT) (tx::Object::extension
 * in the SDK) and gets NULL from any object that does not offer it.
 *
 * Growth follows the ABI's rules: the struct starts with struct_size and only
 * gains members at its end; an incompatible change gets a new id.
 */
#ifndef KNN_INSPECT_H
#define KNN_INSPECT_H

#include <stdint.h>

#define KNN_INSPECT_EXT "com.example.knn_learner.inspect"

typedef struct knn_inspect_ext {
  uint32_t struct_size;
  /* [const] Examples held in memory now (at most max_examples). */
  uint32_t (*stored_examples)(const void* instance);
  /* [const] Examples offered to update() over the learner's life. */
  uint64_t (*examples_seen)(const void* instance);
  /* [const] 1 when input `index` counts in the distance, 0 when feature_drop
   * dropped it or the index is out of range. */
  uint8_t (*uses_input)(const void* instance, uint32_t index);
} knn_inspect_ext;

#endif /* KNN_INSPECT_H */
