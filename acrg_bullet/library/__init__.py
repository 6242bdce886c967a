"""The asset library: parts and meshes, one builder per kind, the URDF/OBJ/catalog writer."""
