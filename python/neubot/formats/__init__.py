"""Readers and writers of the thesis's file formats (appendix A)."""
