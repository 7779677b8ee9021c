# sources of src/volume/io are added here
