"""Tiny, randomly initialised Grounding DINO and SAM, built from configs (no download).

They exercise the real loading and inference code of the ``transformers`` backend (Auto
classes, processors, post-processing, SAM prompting) in seconds on a CPU, for the tests and the
``bench pipeline --stage ground`` smoke figure. Their detections are random: they are NOT
perception and their timings are not real-model figures.

    paths = save_tiny_models("/tmp/tiny")     # {"detector": dir, "sam": dir}
    GroundingParams(backend="transformers", detector_model=paths["detector"],
                    mask_model=paths["sam"])
"""

import os
from typing import Dict, Sequence

VOCAB = ("[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", ".", "the", "a", "red", "green", "blue",
         "yellow", "box", "cylinder", "ball", "sphere", "ketchup", "mug", "bottle", "sauce",
         "table", "tool", "cup", "object", "gray")


def save_tiny_models(directory: str, vocab: Sequence[str] = VOCAB, seed: int = 0,
                     detector_image_edge_px: int = 64, sam_image_px: int = 64) -> Dict[str, str]:
    """Write a tiny Grounding DINO (ResNet backbone, 1-layer BERT, tokenizer from a local
    vocabulary) and a tiny SAM, each with its processor, under ``directory``; return their
    directories (``detector``, ``sam``), loadable with ``from_pretrained``."""
    import torch
    from transformers import (
        BertConfig,
        BertTokenizer,
        GroundingDinoConfig,
        GroundingDinoForObjectDetection,
        GroundingDinoProcessor,
        ResNetConfig,
        SamConfig,
        SamModel,
        SamProcessor,
    )
    from transformers.models.grounding_dino.image_processing_pil_grounding_dino import (
        GroundingDinoImageProcessorPil,
    )
    from transformers.models.sam.image_processing_pil_sam import SamImageProcessorPil

    torch.manual_seed(seed)
    os.makedirs(directory, exist_ok=True)
    vocab_file = os.path.join(directory, "vocab.txt")
    with open(vocab_file, "w") as f:
        f.write("\n".join(vocab) + "\n")
    tokenizer = BertTokenizer(vocab_file, do_lower_case=True)

    backbone = ResNetConfig(num_channels=3, embedding_size=8, hidden_sizes=[8, 16, 16, 16],
                            depths=[1, 1, 1, 1], layer_type="basic",
                            out_features=["stage2", "stage3", "stage4"])
    text = BertConfig(vocab_size=len(vocab), hidden_size=32, num_hidden_layers=1,
                      num_attention_heads=2, intermediate_size=37, max_position_embeddings=64)
    config = GroundingDinoConfig(
        backbone_config=backbone, use_timm_backbone=False, use_pretrained_backbone=False,
        text_config=text, d_model=32, encoder_layers=1, decoder_layers=2, encoder_ffn_dim=32,
        decoder_ffn_dim=32, encoder_attention_heads=2, decoder_attention_heads=2, num_queries=20,
        num_feature_levels=3, encoder_n_points=2, decoder_n_points=2, max_text_len=64)
    detector = GroundingDinoForObjectDetection(config).eval()
    image_processor = GroundingDinoImageProcessorPil(
        size={"shortest_edge": detector_image_edge_px,
              "longest_edge": int(detector_image_edge_px * 1.5)})
    detector_dir = os.path.join(directory, "grounding-dino-tiny-random")
    detector.save_pretrained(detector_dir)
    GroundingDinoProcessor(image_processor=image_processor,
                           tokenizer=tokenizer).save_pretrained(detector_dir)

    patch = 8
    sam_config = SamConfig(
        vision_config=dict(hidden_size=32, output_channels=16, num_hidden_layers=2,
                           num_attention_heads=2, image_size=sam_image_px, patch_size=patch,
                           window_size=4, global_attn_indexes=[1], num_pos_feats=8, mlp_dim=32),
        prompt_encoder_config=dict(hidden_size=16, image_size=sam_image_px, patch_size=patch,
                                   mask_input_channels=4),
        mask_decoder_config=dict(hidden_size=16, mlp_dim=32, num_attention_heads=2,
                                 iou_head_hidden_dim=16))
    sam = SamModel(sam_config).eval()
    sam_dir = os.path.join(directory, "sam-tiny-random")
    sam.save_pretrained(sam_dir)
    SamProcessor(image_processor=SamImageProcessorPil(
        size={"longest_edge": sam_image_px},
        pad_size={"height": sam_image_px, "width": sam_image_px})).save_pretrained(sam_dir)
    return {"detector": detector_dir, "sam": sam_dir}
