# sources of src/volume/phantom are added here
