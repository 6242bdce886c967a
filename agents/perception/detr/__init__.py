"""A DETR-style detector over frozen backbone maps (``--detector detr``), in the modules of DETR's ``models/``.

``box_ops`` (box formats, IoU, GIoU), ``position_encoding`` (sine embeddings of map cells and of
reference points), ``transformer`` (encoder, and Conditional DETR's decoder), ``matcher``
(Hungarian matching), ``criterion`` (the set loss with auxiliary losses), ``model`` (the head:
input projection, transformer, class and box heads).
"""
