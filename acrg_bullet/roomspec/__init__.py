"""The room data model (bottom layer): room specs, materials, the asset catalog reader, geometry and atomic writes."""
