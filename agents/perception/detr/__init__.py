"""The DETR-style detector over frozen backbone maps (``--detector detr``) and its training, in one package.

The network, in the modules of DETR's ``models/``: ``box_ops`` (box formats, IoU, GIoU),
``position_encoding`` (sine embeddings of map cells and of reference points), ``transformer``
(encoder, and Conditional DETR's decoder), ``matcher`` (Hungarian matching), ``criterion`` (the set
loss with auxiliary losses), ``denoising`` (DN-DETR's noised queries), ``model`` (the head: input
projection, transformer, class and box heads). Above them ``detector`` (the head behind the
:class:`~agents.perception.detect.Detector` interface: DETR and ORG rows of a feature store) and
``training`` (``acrg-bench pretrain detector``: the loop, its samples, mAP and the checkpoint's loader).
"""
